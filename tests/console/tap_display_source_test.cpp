#include "console/tap_display_source.hpp"

#include <unistd.h>

#include <memory>

#include <gtest/gtest.h>

namespace aquapool::console {
namespace {

void present(node::FrameTapWriter& tap, std::uint64_t frame) {
  const std::vector<std::uint8_t> rgba(8 * 4 * 4, 7);
  tap.present({.frame = frame, .present_time_ns = static_cast<std::int64_t>(frame) * 1000, .version = frame}, rgba.data());
}

TEST(TapDisplaySourceTest, FollowsATapThroughItsNodesStopAndRestart) {
  const std::string run_id = "source-test-" + std::to_string(getpid());
  const std::string tap = node::tap_name(run_id, "left");
  TapDisplaySource source(run_id);

  auto reading = source.read("left");
  EXPECT_FALSE(reading.frame);
  EXPECT_EQ(reading.problem, "frame tap " + tap + " not found");
  EXPECT_FALSE(reading.host.empty());

  auto writer = std::make_unique<node::FrameTapWriter>(tap, 8, 4);
  EXPECT_EQ(source.read("left").problem, "frame tap " + tap + " holds no frame yet");
  present(*writer, 1);
  present(*writer, 2);
  reading = source.read("left");
  ASSERT_TRUE(reading.frame);
  EXPECT_EQ(reading.frame->info.frame, 2u);
  EXPECT_EQ(reading.recent.size(), 2u);
  EXPECT_EQ(reading.problem, "");

  writer.reset();  // the node stopped
  reading = source.read("left");
  EXPECT_FALSE(reading.frame);
  EXPECT_EQ(reading.problem, "frame tap " + tap + " vanished (its node stopped)");

  writer = std::make_unique<node::FrameTapWriter>(tap, 8, 4);  // and started again
  present(*writer, 0);
  reading = source.read("left");
  ASSERT_TRUE(reading.frame);
  EXPECT_EQ(reading.frame->info.frame, 0u);
}

TEST(TapDisplaySourceTest, AStatusComesFromWhereItIsGiven) {
  TapDisplaySource source("source-status-" + std::to_string(getpid()),
                          [](const std::string& display) -> std::optional<node::NodeStatus> {
                            if (display != "left") return std::nullopt;
                            return node::NodeStatus{.fps = 60, .sync = node::SyncMode::Barrier};
                          });
  ASSERT_TRUE(source.read("left").status);
  EXPECT_EQ(source.read("left").status->sync, node::SyncMode::Barrier);
  EXPECT_FALSE(source.read("right").status);
}

}  // namespace
}  // namespace aquapool::console
