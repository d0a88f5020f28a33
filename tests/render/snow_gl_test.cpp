// Real OSMesa frames of the snow scene: two nodes at the same tick draw identical
// frames, so does one started from a checkpoint, the street fills with snow as ticks pass, and a preset cover draws snow
// without any snowfall.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "render/gl_context.hpp"
#include "render/renderer.hpp"
#include "render/scene_file.hpp"
#include "render/view.hpp"
#include "render/world.hpp"
#include "tests/support/process.hpp"

namespace aquapool::render {
namespace {

const std::string kSource = AQUAPOOL_SOURCE_DIR;
constexpr std::uint32_t kWidth = 320, kHeight = 240;

// scenes/snow.json with fewer flakes and ten times the intensity: the same street,
// filled in a tenth of the ticks (tests run under sanitizers too).
nlohmann::json quick_snow() {
  std::ifstream in(kSource + "/scenes/snow.json");
  nlohmann::json scene = nlohmann::json::parse(in);
  for (auto& effect : scene["effects"]) {
    if (effect["type"] == "snowfall") {
      effect["flakes"] = 1000;
      effect["intensity"] = 3.0;
    }
  }
  return scene;
}

Image draw(OffscreenContext& context, const World& world) {
  const pools::ProjectorElement projector = projector_for_view(world.scene().view, kWidth, kHeight);
  return render_frame(context, world, single_channel_pipe(kWidth, kHeight), {&projector, 1});
}

Image frame_at(OffscreenContext& context, const nlohmann::json& scene, std::uint64_t tick) {
  World world(parse_scene(scene));
  world.step({.tick = tick, .data = {}});
  return draw(context, world);
}

// Pixels brighter than anything of the bare street: snow.
std::size_t white_pixels(const Image& image) {
  std::size_t count = 0;
  const auto& b = image.bytes();
  for (std::size_t i = 0; i + 3 < b.size(); i += 4) {
    if (b[i] > 200 && b[i + 1] > 200 && b[i + 2] > 200) ++count;
  }
  return count;
}

TEST(SnowGLTest, ANodeStartedFromACheckpointDrawsThePixelsOfOneThatSimulatedFromZero) {
  auto context = create_offscreen_context(kWidth, kHeight);
  World writer(parse_scene(quick_snow()));
  writer.step({.tick = 2800, .data = {}});
  const auto checkpoint = writer.save_checkpoint();

  World restarted(parse_scene(quick_snow()));
  restarted.restore_checkpoint(checkpoint);
  restarted.step({.tick = 3000, .data = {}});
  const Image from_checkpoint = draw(*context, restarted);
  const Image from_zero = frame_at(*context, quick_snow(), 3000);
  EXPECT_GT(white_pixels(from_zero), 1000u);  // there is snow to get wrong
  EXPECT_TRUE(from_checkpoint.bytes() == from_zero.bytes());
}

TEST(SnowGLTest, TwoNodesAtTheSameTickDrawIdenticalFrames) {
  auto one = create_offscreen_context(kWidth, kHeight);
  const Image a = frame_at(*one, quick_snow(), 400);
  auto two = create_offscreen_context(kWidth, kHeight);
  const Image b = frame_at(*two, quick_snow(), 400);
  EXPECT_EQ(pixel_difference(a, b), 0u);
}

// Two aquapool-render processes at one tick, as two render nodes would be, and this
// process: the same snow, the same pixels.
TEST(SnowGLTest, SeparateProcessesAtOneTickDrawTheSameSnow) {
  const std::filesystem::path dir = AQUAPOOL_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  const std::string stem = (dir / ("snow_" + std::to_string(::getpid()))).string();
  for (const auto* copy : {"_a.png", "_b.png"}) {
    const auto run = aquapool::test::run({AQUAPOOL_RENDER_TOOL, "--scene", kSource + "/scenes/snow.json", "--tick",
                                          "900", "--size", "160x120", "--out", stem + copy});
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  const Image a = read_png(stem + "_a.png");
  EXPECT_EQ(pixel_difference(a, read_png(stem + "_b.png")), 0u);

  World world(load_scene(kSource + "/scenes/snow.json"));
  world.step({.tick = 900, .data = {}});
  auto context = create_offscreen_context(160, 120);
  const pools::ProjectorElement projector = projector_for_view(world.scene().view, 160, 120);
  EXPECT_EQ(pixel_difference(a, render_frame(*context, world, single_channel_pipe(160, 120), {&projector, 1})), 0u);
  std::filesystem::remove(stem + "_a.png");
  std::filesystem::remove(stem + "_b.png");
}

TEST(SnowGLTest, TheStreetFillsWithSnowAsTicksPass) {
  auto context = create_offscreen_context(kWidth, kHeight);
  const std::size_t bare = white_pixels(frame_at(*context, quick_snow(), 0));
  const std::size_t early = white_pixels(frame_at(*context, quick_snow(), 300));
  const std::size_t late = white_pixels(frame_at(*context, quick_snow(), 3000));
  EXPECT_LT(bare, kWidth * kHeight / 50);
  EXPECT_GT(early, bare);
  EXPECT_GT(late, early);
  EXPECT_GT(late, kWidth * kHeight / 5);
}

TEST(SnowGLTest, APresetCoverDrawsSnowWithoutSnowfall) {
  auto context = create_offscreen_context(kWidth, kHeight);
  std::ifstream in(kSource + "/scenes/snow-preset.json");
  EXPECT_GT(white_pixels(frame_at(*context, nlohmann::json::parse(in), 0)), kWidth * kHeight / 4);
}

}  // namespace
}  // namespace aquapool::render
