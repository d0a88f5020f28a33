#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <unistd.h>

#include "render/error.hpp"
#include "tests/render/gl_test_support.hpp"
#include "tests/support/process.hpp"

namespace aquapool::render {
namespace {

using nlohmann::json;

constexpr std::uint32_t kWidth = 400, kHeight = 300;

json droplet_scene_json() {
  std::ifstream in(test::kSourceDir / "scenes" / "droplet.json");
  return json::parse(in);
}

Image render_tick(OffscreenContext& context, World& world, std::uint64_t tick) {
  world.step({.tick = tick, .data = {}});
  const auto projector = projector_for_view(world.scene().view, kWidth, kHeight);
  return render_frame(context, world, single_channel_pipe(kWidth, kHeight), {&projector, 1});
}

Image render_scene(OffscreenContext& context, const json& j, std::uint64_t tick) {
  World world(parse_scene(j));
  return render_tick(context, world, tick);
}

TEST(DropletGLTest, TwoNodesAtTheSameTickDrawIdenticalFramesHoweverTheyGotThere) {
  auto context = create_offscreen_context(kWidth, kHeight);
  World every(parse_scene(droplet_scene_json())), jumped(parse_scene(droplet_scene_json()));
  for (std::uint64_t t = 0; t < 240; t += 1) every.step({.tick = t, .data = {}});
  const Image a = render_tick(*context, every, 240);
  const Image b = render_tick(*context, jumped, 240);
  std::filesystem::create_directories(test::kOutputDir);
  write_png(a, test::kOutputDir / "droplet_tick240.png");
  EXPECT_EQ(pixel_difference(a, b), 0u);

  auto other_context = create_offscreen_context(kWidth, kHeight);  // another process's node
  World third(parse_scene(droplet_scene_json()));
  EXPECT_EQ(pixel_difference(a, render_tick(*other_context, third, 240)), 0u);
}

TEST(DropletGLTest, TwoRenderProcessesAtOneTickWriteIdenticalFramesAndTheNextTickDiffers) {
  std::filesystem::create_directories(test::kOutputDir);
  const auto stem = (test::kOutputDir / ("droplet_processes_" + std::to_string(::getpid()))).string();
  const auto render = [&](int tick, const std::string& out) {
    return aquapool::test::run({AQUAPOOL_RENDER_TOOL, "--scene", (test::kSourceDir / "scenes" / "droplet.json").string(),
                                "--size", "320x240", "--tick", std::to_string(tick), "--out", out});
  };
  for (const auto& [tick, copy] : {std::pair{500, "_a.png"}, std::pair{500, "_b.png"}, std::pair{501, "_c.png"}}) {
    const auto run = render(tick, stem + copy);
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  const Image a = read_png(stem + "_a.png");
  EXPECT_EQ(pixel_difference(a, read_png(stem + "_b.png")), 0u);
  EXPECT_GT(pixel_difference(a, read_png(stem + "_c.png")), 0u);  // the droplets moved
}

TEST(DropletGLTest, DropletsTrailsAndBumpsEachShowInTheFrame) {
  auto context = create_offscreen_context(kWidth, kHeight);
  const json full = droplet_scene_json();
  const Image frame = render_scene(*context, full, 240);

  json no_droplets = full;
  no_droplets["effects"][0]["rate"] = 0;
  no_droplets["effects"][0]["initial"] = 0;
  const Image bare = render_scene(*context, no_droplets, 240);

  json no_trails = full;
  no_trails["effects"].erase(1);
  const Image dry = render_scene(*context, no_trails, 240);

  json smooth = no_droplets;
  smooth["objects"][0]["bump_height"] = 0;
  const Image flat = render_scene(*context, smooth, 240);

  const std::size_t total = kWidth * kHeight;
  // Droplets cover a few pixels each; trails wet a larger share; bumps light every texel.
  EXPECT_GT(pixel_difference(frame, bare), total / 50);
  EXPECT_GT(pixel_difference(frame, dry), total / 50);
  EXPECT_GT(pixel_difference(bare, flat), total / 4);
  // The surface fills most of the view: few background pixels.
  const Color& bg = parse_scene(full).background;
  std::size_t background = 0;
  for (std::uint32_t y = 0; y < kHeight; ++y) {
    for (std::uint32_t x = 0; x < kWidth; ++x) {
      const Rgba p = bare.at(x, y);
      if (std::abs(p.r - bg[0] * 255) < 2 && std::abs(p.g - bg[1] * 255) < 2) ++background;
    }
  }
  EXPECT_LT(background, total / 3);
}

}  // namespace
}  // namespace aquapool::render
