#include "console/display_view.hpp"

#include <gtest/gtest.h>

namespace aquapool::console {
namespace {

constexpr std::int64_t kMs = 1'000'000;

DisplayReading reading_at(std::int64_t present_ns) {
  DisplayReading r{.host = "h"};
  node::TappedFrame frame;
  frame.info = {.frame = 9, .present_time_ns = present_ns, .version = 42, .commit_time_ns = present_ns - 30 * kMs};
  frame.width = 1;
  frame.height = 1;
  r.frame = frame;
  for (int i = 0; i < 5; ++i) r.recent.push_back({.frame = static_cast<std::uint64_t>(5 + i), .present_time_ns = present_ns - (4 - i) * 100 * kMs});
  return r;
}

TEST(DisplayViewTest, AFreshFrameGivesItsFields) {
  const auto v = view_of({.name = "table"}, reading_at(1000 * kMs), 1200 * kMs, {});
  EXPECT_EQ(v.name, "table");
  EXPECT_EQ(v.host, "h");
  EXPECT_TRUE(v.has_frame);
  EXPECT_EQ(v.frame, 9u);
  EXPECT_EQ(v.version, 42u);
  EXPECT_DOUBLE_EQ(v.state_age_ms, 30.0);
  EXPECT_DOUBLE_EQ(v.fps, 10.0);
  EXPECT_FALSE(v.stale);
  EXPECT_FALSE(v.head_tracked);
  EXPECT_EQ(v.sync, "");
  EXPECT_EQ(v.problem, "");
}

TEST(DisplayViewTest, StaleAndSensorRules) {
  const struct {
    const char* what;
    std::int64_t now_ms, sensor_age_ms;
    bool locked, stopped;
    bool stale, sensor_stale;
    const char* sync;
    const char* problem;
  } cases[] = {
      {"fresh", 1999, 0, false, false, false, false, "", ""},
      {"no frame for more than a second", 2001, 0, false, false, true, false, "", "no new frame for 1001 ms"},
      {"locked budget", 1000, 0, true, false, false, false, "locked", ""},
      {"node said it stopped", 1000, 0, false, true, true, false, "free", "its node stopped"},
      {"sensor fresh", 1000, 499, false, false, false, false, "", ""},
      {"sensor stale", 1000, 501, false, false, false, true, "", ""},
  };
  for (const auto& c : cases) {
    auto r = reading_at(1000 * kMs);
    if (c.locked) r.frame->info.budget_ns = 50 * kMs;
    if (c.sensor_age_ms > 0) r.frame->info.sensor_time_ns = (1000 - c.sensor_age_ms) * kMs;
    if (c.stopped) r.status = node::NodeStatus{.fps = 60, .sync = node::SyncMode::Free, .stopped = true};
    const auto v = view_of({.name = "d"}, r, c.now_ms * kMs, {});
    EXPECT_EQ(v.stale, c.stale) << c.what;
    EXPECT_EQ(v.sensor_stale, c.sensor_stale) << c.what;
    EXPECT_EQ(v.head_tracked, c.sensor_age_ms > 0) << c.what;
    EXPECT_EQ(v.sync, c.sync) << c.what;
    EXPECT_EQ(v.problem, c.problem) << c.what;
  }
}

TEST(DisplayViewTest, NoFrameIsStaleWithTheSourcesReason) {
  const auto v = view_of({.name = "d"}, {.host = "h", .problem = "frame tap x not found"}, 0, {});
  EXPECT_FALSE(v.has_frame);
  EXPECT_TRUE(v.stale);
  EXPECT_EQ(v.problem, "frame tap x not found");
  const auto j = to_json(v);
  EXPECT_TRUE(j["frame"].is_null());
  EXPECT_TRUE(j["version"].is_null());
  EXPECT_EQ(j["stale"], true);
}

}  // namespace
}  // namespace aquapool::console
