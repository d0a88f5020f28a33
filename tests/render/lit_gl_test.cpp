// The lit-object scenes through the real renderer (OSMesa, llvmpipe): the figure lit by
// a panorama per vertex and per pixel, the panorama behind it, the turn, and the
// parts a scene does not declare costing nothing and changing nothing.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "render/scene_file.hpp"
#include "render/view.hpp"
#include "render/world.hpp"

namespace aquapool::render {
namespace {

using nlohmann::json;

const std::filesystem::path kSourceDir = AQUAPOOL_SOURCE_DIR;
const std::filesystem::path kOutputDir = AQUAPOOL_TEST_OUTPUT_DIR;
constexpr std::uint32_t kWidth = 200, kHeight = 150;

class LitGLTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The irradiance cache goes under the build tree, not the user's home.
    ::setenv("XDG_CACHE_HOME", (kOutputDir / "cache").c_str(), 1);
    std::filesystem::create_directories(kOutputDir);
  }

  Image render(const json& scene_json, std::uint64_t tick, const std::string& png = "") {
    World world(parse_scene(scene_json));
    world.step({.tick = tick, .data = {}});
    const pools::ProjectorElement projector = projector_for_view(world.scene().view, kWidth, kHeight);
    Image image = render_frame(*context_, world, single_channel_pipe(kWidth, kHeight), {&projector, 1});
    if (!png.empty()) write_png(image, kOutputDir / png);
    return image;
  }

  static json scene(const std::string& name) {
    std::ifstream in(kSourceDir / "scenes" / name);
    return json::parse(in);
  }

  std::unique_ptr<OffscreenContext> context_ = create_offscreen_context(kWidth, kHeight);
};

bool same_color(Rgba a, Rgba b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// Mean absolute channel difference over the pixels where `mask` differs from `background`.
double mean_difference_on_object(const Image& a, const Image& b, const Image& mask, const Image& background) {
  double sum = 0;
  std::size_t count = 0;
  for (std::uint32_t y = 0; y < a.height(); ++y) {
    for (std::uint32_t x = 0; x < a.width(); ++x) {
      if (same_color(mask.at(x, y), background.at(x, y))) continue;
      const Rgba p = a.at(x, y), q = b.at(x, y);
      sum += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b);
      count += 3;
    }
  }
  return count ? sum / static_cast<double>(count) : 0;
}

TEST_F(LitGLTest, FigureIsLitPerVertexAndPerPixelInFrontOfThePanorama) {
  json per_vertex = scene("lit-object.json");
  json per_pixel = per_vertex;
  per_pixel["effects"][1]["mode"] = "per_pixel";
  json backdrop_only = per_vertex;
  backdrop_only["objects"][0]["scale"] = 1e-4;  // the figure vanishes, the panorama stays
  const Image vertex = render(per_vertex, 0, "lit-object-per-vertex.png");
  const Image pixel = render(per_pixel, 0, "lit-object-per-pixel.png");
  const Image backdrop = render(backdrop_only, 0);
  // The background is the panorama, not the scene's clear colour.
  EXPECT_FALSE(same_color(backdrop.at(2, 2), {5, 5, 8, 255}));
  EXPECT_FALSE(same_color(backdrop.at(2, 2), backdrop.at(kWidth - 3, kHeight / 2)));
  // The figure covers the centre, in the same colours whichever way it is lit.
  EXPECT_FALSE(same_color(vertex.at(kWidth / 2, kHeight / 2), backdrop.at(kWidth / 2, kHeight / 2)));
  const double lit_difference = mean_difference_on_object(vertex, pixel, vertex, backdrop);
  EXPECT_GT(lit_difference, 0.0);
  EXPECT_LT(lit_difference, 6.0);
  EXPECT_EQ(pixel_difference(vertex, render(per_vertex, 0)), 0u);  // deterministic
}

// A view's background is shaded into a texture when the view is first drawn and copied
// from it every frame: every frame the same pixels, for each of two views drawn by one
// World in turn, and the same as a fresh World's first frame of the view.
TEST_F(LitGLTest, CachedBackgroundDrawsTheSamePixelsAsItsShader) {
  const json lit = scene("lit-object.json");
  json aside = lit;
  aside["view"]["eye"] = {0.8, 0.3, 2.0};
  World world(parse_scene(lit));
  world.step({.tick = 0, .data = {}});
  const auto pipe = single_channel_pipe(kWidth, kHeight);
  const pools::ProjectorElement front = projector_for_view(world.scene().view, kWidth, kHeight);
  const pools::ProjectorElement side = projector_for_view(parse_scene(aside).view, kWidth, kHeight);
  for (const pools::ProjectorElement* projector : {&front, &side}) {
    const Image shaded = render_frame(*context_, world, pipe, {projector, 1});
    for (int frame = 0; frame < 3; ++frame) {
      EXPECT_EQ(pixel_difference(render_frame(*context_, world, pipe, {projector, 1}), shaded), 0u) << frame;
    }
  }
  World fresh(parse_scene(lit));
  fresh.step({.tick = 0, .data = {}});
  const Image cached = render_frame(*context_, world, pipe, {&side, 1});
  EXPECT_EQ(pixel_difference(render_frame(*context_, fresh, pipe, {&side, 1}), cached), 0u);
  // Not a blank frame, which would compare equal too: the panorama varies across it.
  EXPECT_FALSE(same_color(cached.at(2, 2), cached.at(kWidth - 3, kHeight / 2)));
}

TEST_F(LitGLTest, FigureTurnsWithTheTick) {
  const json lit = scene("lit-object.json");
  const Image at0 = render(lit, 0, "lit-object-tick0.png");
  const Image at45 = render(lit, 45, "lit-object-tick45.png");
  EXPECT_GT(pixel_difference(at0, at45), 1000u);
}

TEST_F(LitGLTest, CurvilinearLevelZeroDrawsTheMeshAsLoaded) {
  json plain = scene("lit-torus.json");
  plain["effects"].erase(1);
  json level0 = scene("lit-torus.json");
  level0["effects"][1]["level"] = 0;
  const Image as_loaded = render(plain, 0, "lit-torus-as-loaded.png");
  EXPECT_EQ(pixel_difference(as_loaded, render(level0, 0)), 0u);
  EXPECT_GT(pixel_difference(as_loaded, render(scene("lit-torus.json"), 0, "lit-torus-smoothed.png")), 100u);
}

TEST_F(LitGLTest, MeshWithoutLightingEffectsIsDrawnInTheDefaultLight) {
  json plain = scene("lit-object.json");
  plain["effects"] = json::array();
  const Image image = render(plain, 0, "lit-object-default-light.png");
  const Rgba centre = image.at(kWidth / 2, kHeight / 2);
  EXPECT_FALSE(same_color(centre, image.at(2, 2)));
  EXPECT_TRUE(same_color(image.at(2, 2), {5, 5, 8, 255}));  // no panorama behind it
}

}  // namespace
}  // namespace aquapool::render
