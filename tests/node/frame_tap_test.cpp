#include "node/frame_tap.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <thread>

#include "tests/support/eventually.hpp"

namespace aquapool::node {
namespace {

std::string unique_tap(const char* what) { return tap_name("test-" + std::to_string(getpid()), what); }

std::vector<std::uint8_t> solid(std::uint32_t w, std::uint32_t h, std::uint8_t value) {
  return std::vector<std::uint8_t>(std::size_t{w} * h * 4, value);
}

TEST(FrameTapTest, ReaderSeesNothingBeforeTheFirstFrame) {
  FrameTapWriter writer(unique_tap("empty"), 4, 2);
  FrameTapReader reader(unique_tap("empty"));
  EXPECT_FALSE(reader.latest());
  EXPECT_FALSE(reader.shown_at(1'000'000'000));
}

TEST(FrameTapTest, LatestIsTheNewestFrameWithItsInfo) {
  FrameTapWriter writer(unique_tap("latest"), 4, 2);
  FrameTapReader reader(unique_tap("latest"));
  for (std::uint64_t f = 0; f < 10; ++f) {
    writer.present({f, static_cast<std::int64_t>(100 + f), f * 3, f * 5, 7}, solid(4, 2, static_cast<std::uint8_t>(f)).data());
  }
  const auto frame = reader.latest();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->info.frame, 9u);
  EXPECT_EQ(frame->info.version, 27u);
  EXPECT_EQ(frame->info.tick, 45u);
  EXPECT_EQ(frame->width, 4u);
  EXPECT_EQ(frame->height, 2u);
  EXPECT_EQ(frame->rgba, solid(4, 2, 9));
}

TEST(FrameTapTest, ShownAtPicksTheNewestFramePresentedByThatInstant) {
  FrameTapWriter writer(unique_tap("shown"), 2, 2, 4);
  FrameTapReader reader(unique_tap("shown"));
  for (std::uint64_t f = 0; f < 4; ++f) {
    writer.present({f, static_cast<std::int64_t>(1000 * (f + 1)), f, f, 0}, solid(2, 2, static_cast<std::uint8_t>(f)).data());
  }
  EXPECT_FALSE(reader.shown_at(999));
  EXPECT_EQ(reader.shown_at(1000)->info.frame, 0u);
  EXPECT_EQ(reader.shown_at(2500)->info.frame, 1u);
  EXPECT_EQ(reader.shown_at(1'000'000)->info.frame, 3u);
  // A fifth frame overwrites the oldest slot: frame 0 is gone from the ring.
  writer.present({4, 5000, 4, 4, 0}, solid(2, 2, 4).data());
  EXPECT_FALSE(reader.shown_at(1500));
}

TEST(FrameTapTest, AReaderUnderAFastWriterNeverSeesATornFrame) {
  FrameTapWriter writer(unique_tap("torn"), 64, 64, 2);
  FrameTapReader reader(unique_tap("torn"));
  constexpr std::size_t kChecks = 200;
  std::size_t checked = 0;
  std::size_t torn = 0;
  std::atomic<bool> reading{true};
  // The writer keeps overwriting both slots until the reader has checked enough
  // frames, so the two really race however the threads are scheduled.
  std::thread producer([&] {
    for (std::uint64_t f = 0; reading; ++f) {
      writer.present({f, static_cast<std::int64_t>(f), f, f, 0}, solid(64, 64, static_cast<std::uint8_t>(f % 251)).data());
    }
  });
  const auto enough = test::eventually("the reader to check 200 frames", [&] {
    if (auto frame = reader.latest()) {
      const auto expected = static_cast<std::uint8_t>(frame->info.frame % 251);
      for (auto byte : frame->rgba) {
        if (byte != expected) ++torn;
      }
      ++checked;
    }
    return checked >= kChecks;
  }, {.interval = std::chrono::milliseconds(0)});
  reading = false;
  producer.join();
  EXPECT_TRUE(enough);
  EXPECT_EQ(torn, 0u) << "bytes of another frame in a frame";
}

TEST(FrameTapTest, OpeningAMissingTapNamesIt) {
  try {
    FrameTapReader reader(unique_tap("missing"));
    FAIL() << "opened a tap that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aquapool::node
