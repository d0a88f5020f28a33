// The state-level coherence sampler of aquapool-bench compare, and the payload and
// result files it is fed from: exact counts on hand-made timelines, and the
// degenerate inputs (no frames yet, one display, unordered logs, short or zero payloads).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

#include "bench/compare/payload.hpp"
#include "bench/compare/results.hpp"
#include "bench/compare/sampler.hpp"

namespace aquapool::bench::compare {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// A display that shows sequence s[i] from i · 10 ms on.
std::vector<ShownFrame> timeline(const std::vector<std::uint64_t>& sequences) {
  std::vector<ShownFrame> frames;
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    const auto t = static_cast<std::int64_t>(i) * 10 * kMs;
    frames.push_back({t, t, sequences[i], t - 5 * kMs});
  }
  return frames;
}

TEST(CompareSamplerTest, CountsInstantsWhereDisplaysDifferBySteps) {
  const struct {
    const char* name;
    std::vector<std::uint64_t> a, b;
    std::size_t out_of_sync, one_step, more_steps;
  } cases[] = {
      {"identical", {1, 2, 3, 4}, {1, 2, 3, 4}, 0, 0, 0},
      {"one behind at every instant", {1, 2, 3, 4}, {0, 1, 2, 3}, 3, 3, 0},
      {"two behind once", {1, 2, 3, 4}, {1, 2, 1, 4}, 1, 0, 1},
  };
  for (const auto& c : cases) {
    // Instants at 5, 15, 25, 35 ms: each falls inside one frame of both timelines.
    const auto count = sample_displays({timeline(c.a), timeline(c.b)}, {5 * kMs, 15 * kMs, 25 * kMs, 35 * kMs});
    const std::size_t missing = c.b.front() == 0 ? 1 : 0;
    EXPECT_EQ(count.missing, missing) << c.name;
    EXPECT_EQ(count.samples, 4 - missing) << c.name;
    EXPECT_EQ(count.out_of_sync, c.out_of_sync) << c.name;
    EXPECT_EQ(count.one_step, c.one_step) << c.name;
    EXPECT_EQ(count.more_steps, c.more_steps) << c.name;
  }
}

TEST(CompareSamplerTest, AnInstantBeforeADisplaysFirstFrameIsMissingNotOutOfSync) {
  auto late = timeline({1, 2, 3});
  for (auto& f : late) f.present_ns += 100 * kMs;
  const auto count = sample_displays({timeline({1, 2, 3}), late}, {0, 10 * kMs, 20 * kMs});
  EXPECT_EQ(count.missing, 3u);
  EXPECT_EQ(count.samples, 0u);
  EXPECT_EQ(count.out_of_sync, 0u);
}

TEST(CompareSamplerTest, EmptyDisplaysAndZeroInstantsAreCountedNotCrashed) {
  EXPECT_EQ(sample_displays({{}, {}}, {0, 1, 2}).missing, 3u);
  EXPECT_EQ(sample_displays({timeline({1}), timeline({1})}, {}).samples, 0u);
}

TEST(CompareSamplerTest, ImpossibleInputsAreRefusedWithTheReason) {
  EXPECT_THROW(sample_displays({timeline({1})}, {0}), std::invalid_argument);
  EXPECT_THROW(jittered_instants(0, 0, 1, 1), std::invalid_argument);
  EXPECT_THROW(jittered_instants(0, -5, 1, 1), std::invalid_argument);
  auto unordered = timeline({1, 2});
  std::swap(unordered[0], unordered[1]);
  try {
    sample_displays({timeline({1, 2}), unordered}, {0});
    FAIL() << "unordered frames were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("display 1"), std::string::npos) << e.what();
  }
}

TEST(CompareSamplerTest, JitteredInstantsFallOneInEachWindowAndRepeatForASeed) {
  const auto instants = jittered_instants(1000, 50 * kMs, 200, 7);
  ASSERT_EQ(instants.size(), 200u);
  std::set<std::int64_t> offsets;
  for (std::size_t k = 0; k < instants.size(); ++k) {
    const auto window = 1000 + static_cast<std::int64_t>(k) * 50 * kMs;
    EXPECT_GE(instants[k], window);
    EXPECT_LT(instants[k], window + 50 * kMs);
    offsets.insert(instants[k] - window);
  }
  EXPECT_GT(offsets.size(), 190u) << "the phases are spread, not one grid";
  EXPECT_EQ(instants, jittered_instants(1000, 50 * kMs, 200, 7));
  EXPECT_NE(instants, jittered_instants(1000, 50 * kMs, 200, 8));
}

TEST(CompareSamplerTest, ShownLatencyIsTakenAtTheFirstFrameOfEachState) {
  // Sequence 1 shown at 0 and 10 ms (sent at -5 ms), 2 from 20 ms (sent at 15 ms).
  const auto latencies = shown_latencies_ms({timeline({0, 1, 1, 2})});
  ASSERT_EQ(latencies.size(), 2u);
  EXPECT_DOUBLE_EQ(latencies[0], 5.0);
  EXPECT_DOUBLE_EQ(latencies[1], 5.0);
}

TEST(ComparePayloadTest, HeaderRoundTripsAndTheFillCarriesTheSequence) {
  std::vector<std::byte> payload(100 * sizeof(float));
  fill_payload(payload, {123456789, 42, ComparePhase::Measured});
  const auto header = read_payload_header(payload);
  ASSERT_TRUE(header);
  EXPECT_EQ(header->sent_ns, 123456789);
  EXPECT_EQ(header->sequence, 42u);
  EXPECT_EQ(header->phase, ComparePhase::Measured);
  float last = 0;
  std::memcpy(&last, payload.data() + payload.size() - sizeof(float), sizeof(float));
  EXPECT_EQ(last, 42.0f);
}

TEST(ComparePayloadTest, ShortZeroAndUnknownPhasePayloadsAreNotMessages) {
  EXPECT_FALSE(read_payload_header(std::vector<std::byte>(kPayloadHeaderBytes - 1)));
  EXPECT_FALSE(read_payload_header(std::vector<std::byte>(400)));  // a pool's initial zeros
  std::vector<std::byte> payload(400);
  fill_payload(payload, {1, 1, ComparePhase::End});
  payload[16] = std::byte{9};
  EXPECT_FALSE(read_payload_header(payload));
  std::vector<std::byte> too_small(kPayloadHeaderBytes - 4), ragged(kPayloadHeaderBytes + 2);
  EXPECT_THROW(fill_payload(too_small, {1, 1, ComparePhase::WarmUp}), std::invalid_argument);
  EXPECT_THROW(fill_payload(ragged, {1, 1, ComparePhase::WarmUp}), std::invalid_argument);
}

class CompareResultsTest : public ::testing::Test {
 protected:
  std::string path_ = (std::filesystem::temp_directory_path() / ("aquapool-compare-" + std::to_string(getpid()) + ".result")).string();
  void TearDown() override { std::filesystem::remove(path_); }
};

TEST_F(CompareResultsTest, SubscriberAndDisplayResultsRoundTrip) {
  write_subscriber_result(path_, {{{7, 1500}, {8, -3}}, 2, true});
  const auto subscriber = read_subscriber_result(path_);
  ASSERT_EQ(subscriber.measured.size(), 2u);
  EXPECT_EQ(subscriber.measured[1].sequence, 8u);
  EXPECT_EQ(subscriber.measured[1].latency_ns, -3);
  EXPECT_EQ(subscriber.ignored, 2u);
  EXPECT_TRUE(subscriber.saw_end);

  write_display_result(path_, {{{10, 11, 3, 4}}, 0, false});
  const auto display = read_display_result(path_);
  ASSERT_EQ(display.frames.size(), 1u);
  EXPECT_EQ(display.frames[0].present_ns, 11);
  EXPECT_FALSE(display.saw_end);
}

TEST_F(CompareResultsTest, MissingTruncatedAndMalformedFilesNameTheLine) {
  const struct {
    const char* name;
    const char* text;
    const char* expected;
  } cases[] = {
      {"empty", "", "line 1"},
      {"wrong kind", "frames 0 ignored 0 end 1\n", "line 1"},
      {"truncated", "deliveries 2 ignored 0 end 1\n1 100\n", "line 3"},
      {"not a number", "deliveries 1 ignored 0 end 1\nx 100\n", "line 2"},
  };
  for (const auto& c : cases) {
    std::ofstream(path_) << c.text;
    try {
      read_subscriber_result(path_);
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << c.name << ": " << e.what();
    }
  }
  std::filesystem::remove(path_);
  EXPECT_THROW(read_subscriber_result(path_), std::runtime_error);
}

}  // namespace
}  // namespace aquapool::bench::compare
