#include "console/websocket_push.hpp"

#include <gtest/gtest.h>

#include "tests/console/fake_display_source.hpp"

namespace aquapool::console {
namespace {

TEST(WebsocketPushTest, AThumbnailMessageIsALengthAJsonHeaderAndTheJpeg) {
  DisplayView view{.name = "table"};
  view.frame = 12;
  view.present_time_ns = 3000;
  const std::vector<std::uint8_t> jpeg = {0xFF, 0xD8, 0xFF, 0xD9};
  const auto m = thumbnail_message(view, jpeg, {.monotonic_ns = 5000, .epoch_ms = 1.5});
  const std::string header = R"({"display":"table","epoch_ms":1.5,"frame":12,"monotonic_ns":5000,"present_time_ns":3000})";
  ASSERT_EQ(m.size(), 4 + header.size() + jpeg.size());
  EXPECT_EQ(m[0], header.size());
  EXPECT_EQ(m[1], 0);
  EXPECT_EQ(m[2], 0);
  EXPECT_EQ(m[3], 0);
  EXPECT_EQ(std::string(m.begin() + 4, m.begin() + 4 + static_cast<std::ptrdiff_t>(header.size())), header);
  EXPECT_EQ(std::vector<std::uint8_t>(m.end() - 4, m.end()), jpeg);
}

TEST(WebsocketPushTest, APageIsSentEachNewFrameOnceAndAllAgainAfterAResize) {
  FakeDisplaySource source;
  RoomSampler sampler(ConsoleRoom{.displays = {{.name = "a"}, {.name = "b"}}, .columns = 2, .config = {}}, source);
  source.show("a", 1, 100, 1);
  sampler.sample(200);
  ThumbnailPlan plan(320);
  EXPECT_EQ(plan.due(sampler), std::vector<std::size_t>{0});  // b has no frame
  plan.sent(0, 1);
  EXPECT_TRUE(plan.due(sampler).empty());
  source.show("b", 4, 150, 1);
  sampler.sample(300);
  EXPECT_EQ(plan.due(sampler), std::vector<std::size_t>{1});
  plan.sent(1, 4);
  plan.resize(640);
  EXPECT_EQ(plan.width(), 640u);
  EXPECT_EQ(plan.due(sampler), (std::vector<std::size_t>{0, 1}));
}

TEST(WebsocketPushTest, TheRoomMessageIsTheApisDisplays) {
  FakeDisplaySource source;
  RoomSampler sampler(ConsoleRoom{.displays = {{.name = "a"}}, .config = {}}, source);
  sampler.sample(1);
  EXPECT_EQ(nlohmann::json::parse(room_message(sampler)), sampler.displays_json());
}

}  // namespace
}  // namespace aquapool::console
