#include "bench/coherence/pixel_classifier.hpp"

#include <gtest/gtest.h>

namespace aquapool::bench::coherence {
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

}  // namespace
}  // namespace aquapool::bench::coherence
