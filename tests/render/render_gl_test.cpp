#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <unistd.h>

#include "render/error.hpp"
#include "tests/render/gl_test_support.hpp"
#include "tests/support/process.hpp"

namespace aquapool::render {
namespace {

using test::render_at;

const Scene& fan_scene() {
  static const Scene scene = load_scene(test::kSourceDir / "scenes" / "fan.json");
  return scene;
}

std::size_t pixels_of_color(const Image& image, const Color& c) {
  const auto to8 = [](float v) { return static_cast<std::uint8_t>(std::lround(v * 255)); };
  const Rgba want{to8(c[0]), to8(c[1]), to8(c[2]), 255};
  std::size_t n = 0;
  for (std::uint32_t y = 0; y < image.height(); ++y) {
    for (std::uint32_t x = 0; x < image.width(); ++x) n += image.at(x, y) == want ? 1u : 0u;
  }
  return n;
}

Image crop(const Image& image, std::uint32_t x0, std::uint32_t y0, std::uint32_t w, std::uint32_t h) {
  Image out(w, h);
  for (std::uint32_t y = 0; y < h; ++y) {
    for (std::uint32_t x = 0; x < w; ++x) out.set(x, y, image.at(x0 + x, y0 + y));
  }
  return out;
}

std::string file_bytes(const std::filesystem::path& path) {
  std::string bytes(std::filesystem::file_size(path), '\0');
  std::ifstream(path, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

TEST(RenderGLTest, FanFrameShowsEveryPartOfTheFan) {
  auto context = create_offscreen_context(320, 240);
  const Image image = render_at(*context, fan_scene(), 30, 320, 240);
  ASSERT_EQ(image.width(), 320u);
  ASSERT_EQ(image.height(), 240u);
  const Fan& fan = fan_scene().fans[0];
  const std::size_t total = 320 * 240;
  // Flat colours: each part shows up as exactly its colour.
  EXPECT_GT(pixels_of_color(image, fan_scene().background), total / 4);
  EXPECT_GT(pixels_of_color(image, fan.color), total / 20);
  EXPECT_GT(pixels_of_color(image, fan.accent_color), total / 100);
  EXPECT_GT(pixels_of_color(image, fan.hub_color), total / 200);
  EXPECT_LT(pixels_of_color(image, fan_scene().background), total);
}

TEST(RenderGLTest, FramesAreBitIdenticalAcrossContexts) {
  auto first = create_offscreen_context(200, 150);
  const Image a = render_at(*first, fan_scene(), 42.5f, 200, 150);
  first.reset();
  auto second = create_offscreen_context(200, 150);
  const Image b = render_at(*second, fan_scene(), 42.5f, 200, 150);
  EXPECT_EQ(pixel_difference(a, b), 0u);
  EXPECT_EQ(a.bytes(), b.bytes());
}

TEST(RenderGLTest, FramesAreBitIdenticalAcrossProcesses) {
  // Two separate processes of aquapool-render, as two render nodes would be.
  std::filesystem::create_directories(test::kOutputDir);
  const auto stem = test::kOutputDir / ("two_processes_" + std::to_string(::getpid()));
  const std::string a = stem.string() + "_a.png", b = stem.string() + "_b.png";
  for (const auto& out : {a, b}) {
    const auto run = aquapool::test::run({AQUAPOOL_RENDER_TOOL, "--scene",
                                          (test::kSourceDir / "scenes" / "fans-200.json").string(), "--count", "50",
                                          "--size", "400x300", "--angle", "12.25", "40", "77", "--out", out});
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  const std::string bytes_a = file_bytes(a);
  EXPECT_FALSE(bytes_a.empty());
  EXPECT_EQ(bytes_a, file_bytes(b));

  // And this process renders the same frame as they did.
  const Scene scene = load_scene(test::kSourceDir / "scenes" / "fans-200.json", {.grid_count = 50});
  World world(scene);
  SimulationInput input;
  input.data["fan"] = {{12.25f}, {40}};
  input.data["fan"].resize(50, {77});
  world.step(input);
  auto context = create_offscreen_context(400, 300);
  const pools::ProjectorElement projector = projector_for_view(scene.view, 400, 300);
  const Image here = render_frame(*context, world, single_channel_pipe(400, 300), {&projector, 1});
  EXPECT_EQ(pixel_difference(here, read_png(a)), 0u);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(RenderGLTest, LargerAngleStepsGiveMoreDifferingPixels) {
  // What the coherence benchmark relies on: a frame behind by a larger angle differs
  // by more pixels, and the same angle differs by none.
  auto context = create_offscreen_context(400, 300);
  const Image at0 = render_at(*context, fan_scene(), 0, 400, 300);
  EXPECT_EQ(pixel_difference(at0, render_at(*context, fan_scene(), 0, 400, 300)), 0u);
  const std::size_t d1 = pixel_difference(at0, render_at(*context, fan_scene(), 1, 400, 300));
  const std::size_t d5 = pixel_difference(at0, render_at(*context, fan_scene(), 5, 400, 300));
  const std::size_t d20 = pixel_difference(at0, render_at(*context, fan_scene(), 20, 400, 300));
  EXPECT_GT(d1, 0u);
  EXPECT_LT(d1, d5);
  EXPECT_LT(d5, d20);
  // Blade 0 has its own colour, so a quarter turn of a 4-blade fan is still visible.
  EXPECT_GT(pixel_difference(at0, render_at(*context, fan_scene(), 90, 400, 300)), 0u);
}

Scene fan_at_depth(double z) {
  Scene scene = fan_scene();
  scene.fans[0].position[2] = z;
  return scene;
}

TEST(RenderGLTest, StereoLeftAndRightDifferOffTheScreenPlane) {
  pools::ProjectorElement projector = projector_for_view(fan_scene().view, 200, 200);
  projector.eye_separation = 0.065f;
  auto context = create_offscreen_context(400, 200);
  const auto halves = [&](const Scene& scene) {
    const Image both = render_at(*context, scene, 30, side_by_side_stereo_pipe(400, 200), projector);
    return std::pair{crop(both, 0, 0, 200, 200), crop(both, 200, 0, 200, 200)};
  };
  const auto [left_near, right_near] = halves(fan_at_depth(0.5));
  EXPECT_GT(pixel_difference(left_near, right_near), 100u);
  // Zero parallax: an object in the screen plane projects to the same pixels for both eyes.
  const auto [left_flat, right_flat] = halves(fan_at_depth(0.0));
  EXPECT_EQ(pixel_difference(left_flat, right_flat), 0u);
  // Separate channels per eye give the same halves as one display.
  const Image left_only = render_at(*context, fan_at_depth(0.5), 30, single_channel_pipe(200, 200, pools::Eye::Left),
                                    projector);
  EXPECT_EQ(pixel_difference(left_only, left_near), 0u);
}

TEST(RenderGLTest, ChannelViewportsCountRowsFromTheTop) {
  pools::PipeElement pipe = single_channel_pipe(200, 200);
  pipe.channels[0] = {.x = 0, .y = 0, .width = 200, .height = 100, .eye = pools::Eye::Mono, .projector = 0};
  const pools::ProjectorElement projector = projector_for_view(fan_scene().view, 200, 100);
  auto context = create_offscreen_context(64, 64);  // render_frame resizes it to the pipe
  const Image image = render_at(*context, fan_scene(), 30, pipe, projector);
  ASSERT_EQ(image.height(), 200u);
  const Image background(200, 100, image.at(0, 199));
  EXPECT_GT(pixel_difference(crop(image, 0, 0, 200, 100), background), 1000u);
  EXPECT_EQ(pixel_difference(crop(image, 0, 100, 200, 100), background), 0u);
}

TEST(RenderGLTest, PipesThatDoNotFitAreRefused) {
  auto context = create_offscreen_context(100, 100);
  const pools::ProjectorElement projector = projector_for_view(fan_scene().view, 100, 100);
  const World world(fan_scene());
  const auto error = [&](const pools::PipeElement& pipe) -> std::string {
    try {
      render_frame(*context, world, pipe, {&projector, 1});
    } catch (const RenderError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  pools::PipeElement pipe = single_channel_pipe(100, 100);
  pipe.channels[0].projector = 1;
  EXPECT_EQ(error(pipe), "render_frame: channel 0: projector 1 out of range (1 projector elements)");
  pipe = single_channel_pipe(100, 100);
  pipe.channels[0].x = 1;
  EXPECT_EQ(error(pipe), "render_frame: channel 0: viewport 100x100 at (1, 0) is empty or outside the 100x100 display");
  pipe.channel_count = 0;
  EXPECT_EQ(error(pipe), "render_frame: pipe channel_count must be in [1, 4], got 0");

  pools::ProjectorElement flat = projector;
  flat.eye = flat.lower_left;
  try {
    render_frame(*context, world, single_channel_pipe(100, 100), {&flat, 1});
    ADD_FAILURE() << "accepted";
  } catch (const CameraError& e) {
    EXPECT_NE(std::string(e.what()).find("render_frame: channel 0 (projector 0): make_camera: eye"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aquapool::render
