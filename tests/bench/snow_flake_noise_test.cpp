// The reference of the flake-count rows: on open ground the snow's mean depth is the
// closed form intensity × time whatever the flake count, and its scatter over the
// points is the counting noise of a Poisson process, 1/√λ.

#include "bench/scenes/snow_flake_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aquapool::bench::scenes {
namespace {

TEST(SnowFlakeNoiseTest, MeanDepthIsIntensityTimesTime) {
  const FlakeNoise r = measure_flake_noise({.flakes = 8000, .ticks = 1500});
  EXPECT_NEAR(r.expected_m, 0.3 * 150 / 3600, 1e-12);  // 0.3 m/h for 150 simulated seconds
  EXPECT_GT(r.points, 900u);
  EXPECT_NEAR(r.mean_relative, 0, 0.03);
}

TEST(SnowFlakeNoiseTest, ScatterIsTheCountingNoiseAndFallsWithMoreFlakes) {
  const FlakeNoise few = measure_flake_noise({.flakes = 2000, .ticks = 1500});
  const FlakeNoise many = measure_flake_noise({.flakes = 8000, .ticks = 1500});
  EXPECT_NEAR(few.poisson_rms / many.poisson_rms, 2, 1e-9);  // λ grows 4×
  for (const FlakeNoise& r : {few, many}) EXPECT_NEAR(r.rms_relative / r.poisson_rms, 1, 0.15);
  EXPECT_LT(many.rms_relative, few.rms_relative);
}

TEST(SnowFlakeNoiseTest, ImpossibleSpecIsTheSnowfallsError) {
  EXPECT_THROW(measure_flake_noise({.flakes = 2'000'000}), std::invalid_argument);
  EXPECT_THROW(measure_flake_noise({.cell = 0}), std::invalid_argument);
}

}  // namespace
}  // namespace aquapool::bench::scenes
