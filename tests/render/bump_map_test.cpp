#include "render/droplet/bump_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render/error.hpp"
#include "render/image.hpp"
#include "render/objects/bump_surface.hpp"

namespace aquapool::render::droplet {
namespace {

TEST(BumpMapTest, RampGivesTheNormalOfItsSlopeEverywhereBordersIncluded) {
  // h = 0.01 x (metres, x in metres): slope 0.01 along the plane's right.
  const std::uint32_t w = 8, h = 4;
  const Eigen::Vector2d size(0.8, 0.4);  // 0.1 m texels
  std::vector<float> heights;
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) heights.push_back(0.001f * static_cast<float>(x));
  const BumpMap map(w, h, heights, size);
  const Eigen::Vector3f expected = Eigen::Vector3f(-0.01f, 0, 1).normalized();
  for (std::uint32_t y = 0; y < h; ++y) {
    for (std::uint32_t x = 0; x < w; ++x) EXPECT_TRUE(map.normal_at(x, y).isApprox(expected, 1e-6f)) << x << "," << y;
  }
  for (double s : {-1.0, 0.0, 0.5, 1.0, 2.0}) EXPECT_TRUE(map.normal(s, 0.5).isApprox(expected.cast<double>(), 1e-6));
}

TEST(BumpMapTest, TextureLuminanceBecomesHeightWithTheTopRowAtTheTop) {
  Image texture(4, 4, Rgba{0, 0, 0, 255});
  for (std::uint32_t x = 0; x < 4; ++x) texture.set(x, 0, Rgba{255, 255, 255, 255});  // image's top row white
  const BumpMap map = BumpMap::from_luminance(texture_luminance(texture), 4, 0.01, {1, 1});
  EXPECT_FLOAT_EQ(map.height_at(0, 3), 0.01f);  // map row 3 is the plane's top
  EXPECT_FLOAT_EQ(map.height_at(0, 0), 0.0f);
  // The top is high, so the normal there leans down the plane (−y).
  EXPECT_LT(map.normal_at(1, 3).y(), 0.0f);
}

TEST(BumpMapTest, ResamplingKeepsTheMeanHeight) {
  Image texture(64, 32);
  for (std::uint32_t y = 0; y < 32; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) texture.set(x, y, (x + y) % 2 ? Rgba{255, 255, 255, 255} : Rgba{0, 0, 0, 255});
  for (std::uint32_t resolution : {16u, 64u, 128u}) {
    const BumpMap map = BumpMap::from_luminance(texture_luminance(texture), resolution, 1.0, {2, 1});
    EXPECT_EQ(map.width(), resolution);
    EXPECT_EQ(map.height(), resolution / 2);
    double sum = 0;
    for (std::uint32_t y = 0; y < map.height(); ++y)
      for (std::uint32_t x = 0; x < map.width(); ++x) sum += map.height_at(x, y);
    EXPECT_NEAR(sum / (map.width() * map.height()), 0.5, 0.02) << resolution;
  }
}

TEST(BumpMapTest, FootprintAverageWeakensTheBumps) {
  std::vector<float> heights;
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) heights.push_back(0.002f * std::sin(static_cast<float>(x) * 0.8f));
  const BumpMap map(64, 64, heights, {1, 1});
  double single = 0, averaged = 0;
  for (int i = 0; i < 50; ++i) {
    const double s = 0.2 + 0.012 * i;
    single += std::abs(map.footprint_normal(s, 0.5, 0.03, 1).x());
    averaged += std::abs(map.footprint_normal(s, 0.5, 0.03, 5).x());
  }
  EXPECT_LT(averaged, 0.8 * single);
}

TEST(BumpMapTest, RejectsImpossibleMapsWithAClearError) {
  EXPECT_THROW(BumpMap(1, 4, std::vector<float>(4), {1, 1}), SceneError);
  EXPECT_THROW(BumpMap(4, 4, std::vector<float>(15), {1, 1}), SceneError);
  EXPECT_THROW(BumpMap(2, 2, std::vector<float>(4), {0, 1}), SceneError);
  EXPECT_THROW(BumpMap(2, 2, std::vector<float>{0, 1, std::nanf(""), 0}, {1, 1}), SceneError);
  EXPECT_THROW(BumpMap::from_luminance(texture_luminance(Image{}), 16, 0.01, {1, 1}), SceneError);
  EXPECT_THROW(BumpMap::from_luminance(Luminance{2, 2, std::vector<float>(3)}, 16, 0.01, {1, 1}), SceneError);
  try {
    (void)BumpMap::from_luminance(texture_luminance(Image(4, 4)), 1, 0.01, {1, 1});
    ADD_FAILURE() << "resolution 1 accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("resolution must be >= 2, got 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aquapool::render::droplet
