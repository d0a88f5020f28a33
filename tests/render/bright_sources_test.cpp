// Bright-source extraction and the closed-form cap irradiance it lights the sources
// with: the cap formula against numerical integration and its limits; extraction on a
// panorama with one sun texel, with none, with a sun on the φ = ±π seam and at a pole,
// and with NaN/Inf texels; sh9_lights against brute force where plain SH9 rings.

#include "render/ibl/bright_sources.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "render/ibl/cap_irradiance.hpp"
#include "render/ibl/irradiance.hpp"
#include "render/ibl/irradiance_error.hpp"
#include "render/ibl/latlong.hpp"

namespace aquapool::render::ibl {
namespace {

constexpr double kPi = std::numbers::pi;

Panorama filled(std::uint32_t width, float value) {
  return Panorama{width, width / 2, std::vector<float>(static_cast<std::size_t>(width) * (width / 2) * 3, value)};
}

void set_texel(Panorama& p, std::uint32_t x, std::uint32_t y, float value) {
  for (std::uint32_t c = 0; c < 3; ++c) p.rgb[(static_cast<std::size_t>(y) * p.width + x) * 3 + c] = value;
}

// ∫ L dΩ of the red channel over the sphere.
double energy(const Panorama& p) {
  double sum = 0;
  for (std::uint32_t y = 0; y < p.height; ++y) {
    for (std::uint32_t x = 0; x < p.width; ++x) sum += p.at(x, y, 0) * texel_solid_angle(y, p.width, p.height);
  }
  return sum;
}

// ∫ over a cap of half-angle α around +z of max(0, n·ω) dω, by the midpoint rule in
// the cap's own polar coordinates.
double integrated_cap(double alpha, const Eigen::Vector3d& n) {
  constexpr int kSteps = 400;
  double sum = 0;
  for (int i = 0; i < kSteps; ++i) {
    const double t = alpha * (i + 0.5) / kSteps;
    for (int j = 0; j < kSteps; ++j) {
      const double p = 2 * kPi * (j + 0.5) / kSteps;
      const Eigen::Vector3d w(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
      sum += std::max(0.0, n.dot(w)) * std::sin(t) * (alpha / kSteps) * (2 * kPi / kSteps);
    }
  }
  return sum;
}

TEST(CapIrradianceTest, MatchesNumericalIntegrationAboveAcrossAndBelowTheHorizon) {
  for (double alpha : {0.02, 0.2, 0.6}) {
    const double s2 = std::sin(alpha) * std::sin(alpha);
    for (double beta : {0.0, 0.7, kPi / 2 - alpha / 2, kPi / 2, kPi / 2 + alpha / 2, 2.5}) {
      const Eigen::Vector3d n(std::sin(beta), 0, std::cos(beta));
      const double expected = integrated_cap(alpha, n);
      EXPECT_NEAR(cap_irradiance(static_cast<float>(std::cos(beta)), static_cast<float>(s2)), expected,
                  2e-4 * kPi * s2 + 1e-9)
          << "alpha " << alpha << " beta " << beta;
    }
  }
}

TEST(CapIrradianceTest, LimitsAreThePointSourceTheHemisphereAndZero) {
  EXPECT_NEAR(cap_irradiance(1, 1e-6f), kPi * 1e-6, 1e-12);
  EXPECT_NEAR(cap_irradiance(0.5f, 1e-6f), 0.5 * kPi * 1e-6, 1e-12);
  EXPECT_EQ(cap_irradiance(-0.5f, 1e-6f), 0.0f);
  EXPECT_EQ(cap_irradiance(0.5f, 0), 0.0f);  // a point has no power per unit radiance
  EXPECT_NEAR(cap_irradiance(1, 1), kPi, 1e-6);   // a hemisphere overhead
  EXPECT_NEAR(cap_irradiance(0, 1), kPi / 2, 1e-6);
  EXPECT_NEAR(cap_sin_squared(2 * kPi), 1.0, 1e-12);
  EXPECT_NEAR(cap_sin_squared(2 * kPi * (1 - std::cos(0.3))), std::sin(0.3) * std::sin(0.3), 1e-12);
}

// One cap of power P and solid angle Ω is lit as the uniform cap of radiance P / Ω, at
// every angle: above, across and below the horizon.
TEST(CapIrradianceTest, SourceLightsLightOneCapAsTheClosedForm) {
  const double alpha = 0.05, omega = 2 * kPi * (1 - std::cos(alpha));
  const SourceLights lights({{Eigen::Vector3d::UnitY(), Eigen::Vector3d(3, 2, 1), omega}});
  for (double beta = 0; beta < kPi; beta += 0.01) {
    const Eigen::Vector3d n(std::sin(beta), std::cos(beta), 0);
    const double expected = cap_irradiance(static_cast<float>(std::cos(beta)), static_cast<float>(cap_sin_squared(omega)));
    // Where the horizon cuts the cap the lights use the closed form's small-cap
    // expansion, good to about 10⁻⁴ of the light's power.
    EXPECT_NEAR(lights.irradiance(n).x(), 3 * expected / omega, 2e-4 * 3) << beta;
  }
}

TEST(BrightSourcesTest, OneSunTexelBecomesOneLightCarryingItsExcess) {
  Panorama p = filled(128, 1.0f);
  set_texel(p, 40, 20, 1e5f);
  const SourceSplit split = extract_bright_sources(p, 64);
  ASSERT_EQ(split.sources.size(), 1u);
  const BrightSource& sun = split.sources[0];
  const double omega = texel_solid_angle(20, 128, 64);
  EXPECT_LT((sun.direction - texel_direction(40, 20, 128, 64)).norm(), 1e-9);
  EXPECT_NEAR(sun.solid_angle, 0.0, 1e-9);  // one texel is a point, as brute force counts it
  EXPECT_NEAR(sun.power.x(), (1e5 - split.threshold) * omega, 1e-6 * 1e5 * omega);
  // The split keeps the energy: residual (box-filtered by solid angle) plus the light.
  EXPECT_NEAR(energy(split.residual) + sun.power.x(), energy(p), 1e-6 * energy(p));
  EXPECT_EQ(split.residual.width, 128 / kResidualDownsample);
  for (float v : split.residual.rgb) ASSERT_LE(v, split.threshold * (1 + 1e-6));
}

// A black panorama has nothing to take out; an even one has no source either, but
// everything above the floor (a quarter of its level) becomes lights, and the split
// keeps the whole energy: the residual at the threshold, the rest in the lights.
TEST(BrightSourcesTest, APanoramaWithoutASourceKeepsItsEnergyInTheSplit) {
  const Panorama black = filled(64, 0.0f);
  const SourceSplit none = extract_bright_sources(black, 64);
  EXPECT_TRUE(none.sources.empty());
  EXPECT_EQ(energy(none.residual), 0.0);
  const Panorama even = filled(256, 2.0f);
  const SourceSplit split = extract_bright_sources(even, 1024);
  EXPECT_NEAR(split.threshold, kSourceFloor * 2.0, 1e-5);
  Eigen::Vector3d lights = Eigen::Vector3d::Zero();
  for (const BrightSource& s : split.sources) lights += s.power;
  EXPECT_NEAR(lights.x() + 4 * kPi * split.threshold, 4 * kPi * 2.0, 1e-4);
  for (float v : extract_bright_sources(even, /*max_lights=*/0).residual.rgb) ASSERT_NEAR(v, 2.0f, 1e-5f);
}

// The lights and the residual together integrate to what brute force gives the whole
// panorama, wherever the sun is: inside, on the φ = ±π seam (two texels either side of
// it, in the first and last block column), and in the first row at the zenith.
TEST(BrightSourcesTest, SunOnTheSeamAndAtThePoleIsLitAsBruteForceLightsIt) {
  const struct {
    const char* where;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> texels;
  } cases[] = {
      {"inside", {{160, 80}}},
      {"seam", {{0, 120}, {511, 120}}},
      {"zenith", {{5, 0}, {300, 0}}},
      {"nadir", {{400, 255}}},
  };
  for (const auto& c : cases) {
    Panorama p = filled(512, 1.0f);
    for (const auto& [x, y] : c.texels) set_texel(p, x, y, 1e5f);
    // The sun texels are the brightest: with as many lights as suns, each is one.
    EXPECT_EQ(extract_bright_sources(p, static_cast<std::uint32_t>(c.texels.size())).sources.size(), c.texels.size())
        << c.where;
    const Panorama brute = compute_irradiance(p, {IrradianceMethod::Brute, 32, 1, 1, 1});
    const Panorama lit = compute_irradiance(p, {IrradianceMethod::Sh9Lights, 32, 1, 1, 1, 1024});
    const Panorama sh9 = compute_irradiance(p, {IrradianceMethod::Sh9, 32, 1, 1, 1});
    const IrradianceError with_lights = relative_error(lit, brute), plain = relative_error(sh9, brute);
    EXPECT_LT(with_lights.mean, 0.01) << c.where;
    EXPECT_LT(with_lights.max, 0.05) << c.where;
    // Plain SH9 rings: by 35 % and 89 % on the far side of a sun inside and on the seam;
    // a sun at a pole is nearly zonal and rings far less, but still more.
    EXPECT_GT(plain.max, 4 * with_lights.max) << c.where;
  }
}

TEST(BrightSourcesTest, NanAndInfTexelsSanitizedFirstGiveFiniteLights) {
  Panorama p = filled(64, 1.0f);
  p.rgb[0] = std::nanf("");
  p.rgb[300] = std::numeric_limits<float>::infinity();
  p.rgb[301] = std::numeric_limits<float>::infinity();
  p.rgb[302] = std::numeric_limits<float>::infinity();
  p.rgb[900] = -std::numeric_limits<float>::infinity();
  sanitize(p);
  const SourceSplit split = extract_bright_sources(p, 64);
  ASSERT_EQ(split.sources.size(), 1u);  // the +Inf texel, now kMaxRadiance
  EXPECT_TRUE(split.sources[0].power.allFinite());
  for (float v : compute_irradiance(p, {IrradianceMethod::Sh9Lights, 16, 1, 1, 1, 64}).rgb) {
    ASSERT_TRUE(std::isfinite(v) && v >= 0);
  }
}

// 256 × 128 is 16 × 8 blocks; five of them hold a bright texel each.
TEST(BrightSourcesTest, AtMostMaxLightsBlocksBecomeLightsTheBrightestFirst) {
  Panorama p = filled(256, 1.0f);
  for (std::uint32_t k = 0; k < 5; ++k) set_texel(p, kSourceBlock * (3 * k) + 5, kSourceBlock * k + 5, 1e4f);
  // 64 lights: the threshold is the 65th brightest block, the sky's level, so only the
  // five blocks brighter than the sky give any; with more lights than blocks the floor
  // (a quarter of the mean) is the threshold and every block gives one.
  EXPECT_EQ(extract_bright_sources(p, 64).sources.size(), 5u);
  EXPECT_EQ(extract_bright_sources(p, 1024).sources.size(), 128u);
  const SourceSplit five = extract_bright_sources(p, 5);
  ASSERT_EQ(five.sources.size(), 5u);
  for (const BrightSource& s : five.sources) EXPECT_NEAR(s.solid_angle, 0.0, 1e-9);  // each a single texel
}

TEST(BrightSourcesTest, ASquarePanoramaIsRejected) {
  const Panorama square{8, 8, std::vector<float>(8 * 8 * 3, 1.0f)};
  EXPECT_THROW(extract_bright_sources(square, 4), PanoramaError);
}

}  // namespace
}  // namespace aquapool::render::ibl
