// Snow covers and the kerb rule: limits, walls, the hard cases of issue 4 (a cell hit
// a million times, extreme deposits, both kerb sides full at once) and no crack
// between joined covers.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "render/snow/snow_field.hpp"

namespace aquapool::render::snow {
namespace {

CoverSpec flat(double size_x, double size_z, double base_y = 0) {
  return {.name = "flat", .min_x = 0, .min_z = 0, .size_x = size_x, .size_z = size_z, .base_y = base_y,
          .ridge = Ridge::None, .ridge_rise = 0, .opaque_depth = 0.05f, .walls = {}};
}

CoverSettings settings(double cell, float max_depth = 1.0f, float edge = 0.1f) {
  return {.cell_size = cell, .max_depth = max_depth, .edge_max_depth = edge, .wall_factor = 2.0f};
}

TEST(SnowCoverTest, PointsSpanTheRectangleAndNearestFindsTheClosest) {
  const SnowCover c(flat(2, 1), settings(0.5));
  EXPECT_EQ(c.columns(), 5u);
  EXPECT_EQ(c.rows(), 3u);
  EXPECT_EQ(c.nearest(0.74, 0.26), c.index(1, 1));
  EXPECT_EQ(c.nearest(2.0, 1.0), c.index(4, 2));
  EXPECT_FALSE(c.nearest(-0.01, 0.5).has_value());
  EXPECT_FALSE(c.nearest(1.0, 1.01).has_value());
  EXPECT_FALSE(c.nearest(std::nan(""), 0.5).has_value());
}

TEST(SnowCoverTest, ARidgeRoofHasItsRidgeOnARowOfPoints) {
  CoverSpec roof = flat(3, 3, 3.0);
  roof.ridge = Ridge::AlongX;
  roof.ridge_rise = 2;
  const SnowCover c(roof, settings(1.0));  // 3 intervals asked, 4 given
  ASSERT_EQ(c.rows(), 5u);
  EXPECT_DOUBLE_EQ(c.ground(c.index(1, 2)), 5.0);
  EXPECT_DOUBLE_EQ(c.ground(c.index(1, 0)), 3.0);
  EXPECT_DOUBLE_EQ(c.ground(c.index(1, 4)), 3.0);
}

TEST(SnowCoverTest, EdgesStopAtTheirMaximumAndTheInteriorAtTheCoverMaximum) {
  SnowCover c(flat(2, 2), settings(0.5, 1.0f, 0.1f));
  for (int i = 0; i < 100; ++i) {
    c.deposit(c.index(0, 2), 0.05f);
    c.deposit(c.index(2, 2), 0.05f);
  }
  EXPECT_FLOAT_EQ(c.depth(c.index(0, 2)), 0.1f);
  EXPECT_FLOAT_EQ(c.depth(c.index(2, 2)), 1.0f);
}

TEST(SnowCoverTest, SnowByAWallGrowsFasterAndIsNotHeldDownAsAnEdge) {
  CoverSpec pavement = flat(2, 2);
  pavement.walls.push_back({.side = Side::MaxZ, .from = 0, .to = 1});
  SnowCover c(pavement, settings(0.5, 1.0f, 0.1f));
  c.deposit(c.index(1, 4), 0.2f);  // on the wall's edge
  c.deposit(c.index(1, 3), 0.2f);  // one cell from the wall
  c.deposit(c.index(3, 4), 0.2f);  // same edge, past the wall's end
  c.deposit(c.index(1, 2), 0.2f);  // interior, away from the wall
  EXPECT_FLOAT_EQ(c.depth(c.index(1, 4)), 0.4f);
  EXPECT_FLOAT_EQ(c.depth(c.index(1, 3)), 0.4f);
  EXPECT_FLOAT_EQ(c.depth(c.index(3, 4)), 0.1f);
  EXPECT_FLOAT_EQ(c.depth(c.index(1, 2)), 0.2f);
}

TEST(SnowCoverTest, BadDepositsAddNothingAndAnInfiniteOneFillsToTheLimit) {
  SnowCover c(flat(2, 2), settings(0.5));
  const std::size_t p = c.index(2, 2);
  const std::uint64_t version = c.version();
  for (float bad : {-1.0f, 0.0f, std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::infinity()}) {
    c.deposit(p, bad);
  }
  EXPECT_EQ(c.depth(p), 0.0f);
  EXPECT_EQ(c.version(), version);
  c.deposit(p, std::numeric_limits<float>::infinity());
  EXPECT_EQ(c.depth(p), 1.0f);
}

// One cell hit a million times: each float add rounds to the depth's ulp, which costs
// under 1% over the million (docs/SNOW.md) while the depth is below the cover's
// maximum, and the depth stops at the maximum.
TEST(SnowCoverTest, ACellHitAMillionTimesIsAccurateThenBounded) {
  SnowCover below(flat(2, 2), settings(0.5, 10.0f));
  SnowCover capped(flat(2, 2), settings(0.5, 1.0f));
  const std::size_t p = below.index(2, 2);
  constexpr int kHits = 1'000'000;
  constexpr float kFlake = 5e-6f;  // 5 m over a million hits
  double exact = 0;
  for (int i = 0; i < kHits; ++i) {
    below.deposit(p, kFlake);
    capped.deposit(p, kFlake);
    exact += static_cast<double>(kFlake);
  }
  EXPECT_NEAR(below.depth(p), exact, exact * 2e-2);
  EXPECT_EQ(capped.depth(p), 1.0f);
  EXPECT_TRUE(std::isfinite(below.depth(p)));
}

TEST(SnowCoverTest, ImpossibleCoversAreRefusedNamingTheProblem) {
  const struct {
    const char* name;
    CoverSpec spec;
    CoverSettings settings;
    const char* message;
  } cases[] = {
      {"zero size", flat(0, 1), settings(0.5), "size must be finite and > 0"},
      {"NaN size", flat(std::nan(""), 1), settings(0.5), "size must be finite and > 0"},
      {"zero cell", flat(1, 1), settings(0), "cell size must be finite and > 0"},
      {"too many points", flat(1000, 1000), settings(0.001), "the cell size is too small"},
  };
  for (const auto& c : cases) {
    try {
      SnowCover cover(c.spec, c.settings);
      ADD_FAILURE() << c.name << ": no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.name << ": " << e.what();
    }
  }
}

// A road at y = 0 and a pavement raised 0.15 by a kerb along z = 1.
SnowField road_and_pavement(float edge_max = 0.05f) {
  std::vector<std::unique_ptr<SnowCover>> covers;
  covers.push_back(std::make_unique<SnowCover>(flat(2, 1, 0.0), settings(0.25, 1.0f, edge_max)));
  CoverSpec pavement = flat(2, 1, 0.15);
  pavement.min_z = 1;
  covers.push_back(std::make_unique<SnowCover>(pavement, settings(0.25, 1.0f, edge_max)));
  return SnowField(std::move(covers), {{.low = 0, .high = 1, .low_side = Side::MaxZ, .high_side = Side::MinZ}});
}

// Where the covers have joined, their tops meet.
void expect_no_crack(const SnowField& f) {
  for (std::size_t k = 0; k < f.kerb_length(0); ++k) {
    if (!f.joined(0, k)) continue;
    const double low = f.cover(0).top(f.kerb_low_point(0, k)), high = f.cover(1).top(f.kerb_high_point(0, k));
    EXPECT_NEAR(low, high, 1e-6) << "kerb point " << k;
  }
}

TEST(SnowFieldTest, TheRoadRisesToTheKerbThenTheTwoCoversJoinWithoutACrack) {
  SnowField f = road_and_pavement();
  const std::size_t k = 3;
  const std::size_t road = f.kerb_low_point(0, k), pavement = f.kerb_high_point(0, k);
  for (int i = 0; i < 14; ++i) f.deposit({0, road}, 0.01f);
  f.settle();
  EXPECT_FALSE(f.joined(0, k));
  EXPECT_NEAR(f.cover(0).depth(road), 0.14f, 1e-6);
  for (int i = 0; i < 5; ++i) f.deposit({0, road}, 0.01f);
  EXPECT_FLOAT_EQ(f.cover(0).depth(road), 0.15f);  // held at the kerb's height
  f.settle();
  EXPECT_TRUE(f.joined(0, k));
  // Past the join both sides grow beyond their edge maxima, as one blanket.
  for (int i = 0; i < 20; ++i) {
    f.deposit({1, pavement}, 0.01f);
    f.settle();
  }
  EXPECT_GT(f.cover(1).depth(pavement), 0.05f);
  EXPECT_GT(f.cover(0).depth(road), 0.15f);
  expect_no_crack(f);
}

TEST(SnowFieldTest, BothKerbSidesFullInTheSameTickJoinToTheHigherTop) {
  SnowField f = road_and_pavement(0.05f);
  for (std::size_t k = 0; k < f.kerb_length(0); ++k) {
    f.deposit({0, f.kerb_low_point(0, k)}, 1.0f);   // capped at the kerb height, 0.15
    f.deposit({1, f.kerb_high_point(0, k)}, 1.0f);  // capped at the edge maximum, 0.05
  }
  f.settle();
  for (std::size_t k = 0; k < f.kerb_length(0); ++k) {
    EXPECT_TRUE(f.joined(0, k));
    EXPECT_NEAR(f.cover(0).top(f.kerb_low_point(0, k)), 0.20, 1e-6);
    EXPECT_GE(f.cover(0).depth(f.kerb_low_point(0, k)), 0.0f);
  }
  expect_no_crack(f);
}

TEST(SnowFieldTest, AKerbBetweenMismatchedSidesIsRefused) {
  std::vector<std::unique_ptr<SnowCover>> covers;
  covers.push_back(std::make_unique<SnowCover>(flat(2, 1), settings(0.25)));
  covers.push_back(std::make_unique<SnowCover>(flat(3, 1), settings(0.25)));
  EXPECT_THROW(SnowField(std::move(covers), {{.low = 0, .high = 1, .low_side = Side::MaxZ, .high_side = Side::MinZ}}),
               std::invalid_argument);
  EXPECT_THROW(SnowField({}, {{.low = 0, .high = 0, .low_side = Side::MaxZ, .high_side = Side::MinZ}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace aquapool::render::snow
