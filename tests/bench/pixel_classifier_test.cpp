#include "bench/coherence/pixel_classifier.hpp"

#include <gtest/gtest.h>

#include "bench/harness/stats.hpp"

namespace aquapool::bench {
namespace {

TEST(PixelClassifierTest, IdenticalFramesAreZeroStepsApart) {
  const PixelClassifier c({1000, 2000, 2900});
  EXPECT_EQ(c.steps(0), 0u);
}

TEST(PixelClassifierTest, ACountIsTheNearestCalibratedStep) {
  const struct {
    std::size_t pixels, steps;
  } cases[] = {{1, 1}, {999, 1}, {1400, 1}, {1600, 2}, {2000, 2}, {2500, 3}, {100000, 3}};
  const PixelClassifier c({1000, 2000, 2900});
  for (const auto& k : cases) EXPECT_EQ(c.steps(k.pixels), k.steps) << k.pixels << " pixels";
}

TEST(PixelClassifierTest, NonMonotonicCalibrationStillPicksTheNearest) {
  // A four-bladed fan turned by 80° looks almost like one turned by 10°.
  const PixelClassifier c({1000, 5000, 1200});
  EXPECT_EQ(c.steps(1150), 3u);
  EXPECT_EQ(c.steps(900), 1u);
}

TEST(PixelClassifierTest, RejectsAnEmptyOrZeroCalibration) {
  EXPECT_THROW(PixelClassifier({}), std::invalid_argument);
  EXPECT_THROW(PixelClassifier({100, 0}), std::invalid_argument);
}

TEST(StatsTest, NearestRankPercentiles) {
  std::vector<double> samples;
  for (int i = 100; i >= 1; --i) samples.push_back(i);
  const auto s = summarize(samples);
  EXPECT_EQ(s.count, 100u);
  EXPECT_EQ(s.p50, 50);
  EXPECT_EQ(s.p99, 99);
  EXPECT_EQ(s.max, 100);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(summarize({}).count, 0u);
}

}  // namespace
}  // namespace aquapool::bench
