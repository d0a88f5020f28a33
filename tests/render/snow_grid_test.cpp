// Triangulation patterns and normal methods of the snow paper (§3.1, §3.2) on known
// surfaces: flat, tilted, a ridge roof, and degenerate grids.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "render/snow/normals.hpp"
#include "render/snow/triangulation.hpp"

namespace aquapool::render::snow {
namespace {

constexpr NormalMethod kMethods[] = {NormalMethod::Single, NormalMethod::Paired, NormalMethod::Faces};
constexpr Pattern kPatterns[] = {Pattern::Uniform, Pattern::Alternating, Pattern::Paper};

template <class Height>
HeightGrid grid_of(std::uint32_t columns, std::uint32_t rows, double step, Height height) {
  HeightGrid g{.columns = columns, .rows = rows, .step_x = step, .step_z = step, .origin_x = 0, .origin_z = 0,
               .heights = {}};
  for (std::uint32_t r = 0; r < rows; ++r) {
    for (std::uint32_t c = 0; c < columns; ++c) g.heights.push_back(height(c * step, r * step));
  }
  return g;
}

TEST(SnowTriangulationTest, EveryQuadGivesTwoUpwardTrianglesInEveryPattern) {
  for (Pattern p : kPatterns) {
    const HeightGrid g = grid_of(7, 5, 1.0, [](double, double) { return 0.0; });
    const auto indices = triangulate(g.columns, g.rows, p);
    ASSERT_EQ(indices.size(), 6u * 4 * 6) << pattern_name(p);
    for (std::size_t t = 0; t < indices.size(); t += 3) {
      auto at = [&](std::size_t k) { return g.point(indices[t + k] % g.columns, indices[t + k] / g.columns); };
      const Eigen::Vector3d n = (at(1) - at(0)).cross(at(2) - at(0));
      // Twice the area of half a unit quad, pointing up.
      EXPECT_NEAR(n[1], 1.0, 1e-12) << pattern_name(p) << " triangle " << t / 3;
    }
  }
}

TEST(SnowTriangulationTest, PatternsFlipDiagonalsAsThePapersFigures) {
  const struct {
    Pattern pattern;
    std::uint32_t row;
    bool expected[8];
  } cases[] = {
      {Pattern::Uniform, 0, {true, true, true, true, true, true, true, true}},
      {Pattern::Alternating, 0, {true, false, true, false, true, false, true, false}},
      {Pattern::Alternating, 1, {true, false, true, false, true, false, true, false}},
      // Figure 4: two pairs one way, two the other; the next row displaced by one.
      {Pattern::Paper, 0, {true, true, false, false, true, true, false, false}},
      {Pattern::Paper, 1, {true, false, false, true, true, false, false, true}},
  };
  for (const auto& c : cases) {
    for (std::uint32_t column = 0; column < 8; ++column) {
      EXPECT_EQ(splits_on_main_diagonal(c.pattern, column, c.row), c.expected[column])
          << pattern_name(c.pattern) << " row " << c.row << " column " << column;
    }
  }
}

TEST(SnowTriangulationTest, ALineOfPointsHasNoTriangles) {
  EXPECT_TRUE(triangulate(1, 9, Pattern::Paper).empty());
  EXPECT_TRUE(triangulate(9, 1, Pattern::Paper).empty());
  EXPECT_EQ(triangulate(2, 2, Pattern::Paper).size(), 6u);
}

// The straight-line artefact measure of the accuracy report's pattern rows.
TEST(SnowTriangulationTest, StraightDiagonalRunsAreLongOnlyForTheUniformPattern) {
  struct Case {
    std::uint32_t columns, rows;
    Pattern pattern;
    double mean_run;
  };
  const Case cases[] = {
      // 4x4 quads: one diagonal line of 4, two each of 3, 2, 1: (16 + 18 + 8 + 2) / 16.
      {5, 5, Pattern::Uniform, 44.0 / 16},
      {5, 5, Pattern::Alternating, 1},  // a diagonal neighbour always splits the other way
      // Two quads one way, two the other, rows displaced by one: runs of two, cut to one
      // at the grid's edges.
      {5, 5, Pattern::Paper, 1.625},
      {2, 2, Pattern::Uniform, 1},
      {9, 2, Pattern::Uniform, 1},     // one row of quads: no run crosses a row
      {2, 9, Pattern::Alternating, 1},
      {1, 5, Pattern::Uniform, 0},     // no quads
      {5, 0, Pattern::Paper, 0},
  };
  for (const auto& c : cases) {
    EXPECT_DOUBLE_EQ(mean_straight_diagonal_run(c.columns, c.rows, c.pattern), c.mean_run)
        << c.columns << "x" << c.rows << " " << pattern_name(c.pattern);
  }
}

TEST(SnowNormalsTest, ATiltedPlaneGetsItsExactNormalEverywhereByEveryMethod) {
  const HeightGrid g = grid_of(6, 4, 0.5, [](double x, double z) { return 0.3 * x - 0.2 * z; });
  const Eigen::Vector3d exact = Eigen::Vector3d(-0.3, 1, 0.2).normalized();
  for (NormalMethod m : kMethods) {
    for (const Eigen::Vector3f& n : vertex_normals(g, m, Pattern::Paper)) {
      EXPECT_NEAR((n.cast<double>() - exact).norm(), 0, 1e-6) << normal_method_name(m);
    }
  }
}

// §3.2: "The normals will point straight upwards on the ridge with the more advanced
// method ... with the method only considering three points, the normals at the ridge
// will point in the same direction as the other normals on one roof side."
TEST(SnowNormalsTest, AtTheRidgePairedNormalsPointUpAndSingleOnesLeanToOneSide) {
  constexpr std::uint32_t kRows = 9;  // ridge at row 4, z = 2
  const HeightGrid roof = grid_of(5, kRows, 0.5, [](double, double z) { return 3 - std::abs(z - 2.0); });
  const auto paired = vertex_normals(roof, NormalMethod::Paired, Pattern::Paper);
  const auto single = vertex_normals(roof, NormalMethod::Single, Pattern::Paper);
  const Eigen::Vector3f far_side = Eigen::Vector3f(0, 1, 1).normalized();  // the slope falling towards +z
  for (std::uint32_t c = 1; c + 1 < roof.columns; ++c) {
    const std::size_t ridge = roof.index(c, 4);
    EXPECT_NEAR(paired[ridge][0], 0, 1e-6);
    EXPECT_NEAR(paired[ridge][1], 1, 1e-6);
    EXPECT_NEAR(paired[ridge][2], 0, 1e-6);
    EXPECT_NEAR((single[ridge] - far_side).norm(), 0, 1e-6);
  }
}

TEST(SnowNormalsTest, DegenerateGridsGiveFiniteUpwardUnitNormals) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const struct {
    const char* name;
    HeightGrid grid;
  } cases[] = {
      {"1x1", grid_of(1, 1, 1.0, [](double, double) { return 2.0; })},
      {"1xN", grid_of(1, 7, 0.25, [](double, double z) { return z * z; })},
      {"Nx1", grid_of(7, 1, 0.25, [](double x, double) { return std::sin(x); })},
      {"2x2", grid_of(2, 2, 1.0, [](double x, double z) { return x * 5 + z; })},
      {"vertical cliff", grid_of(3, 3, 1e-9, [](double x, double) { return x > 0 ? 1e6 : 0.0; })},
      {"NaN height", grid_of(3, 3, 1.0, [nan](double x, double) { return x == 1 ? nan : 0.0; })},
  };
  for (const auto& c : cases) {
    for (NormalMethod m : kMethods) {
      const auto normals = vertex_normals(c.grid, m, Pattern::Paper);
      ASSERT_EQ(normals.size(), c.grid.size());
      for (const Eigen::Vector3f& n : normals) {
        EXPECT_TRUE(n.allFinite()) << c.name << " " << normal_method_name(m);
        EXPECT_GT(n[1], 0) << c.name << " " << normal_method_name(m);
        EXPECT_NEAR(n.norm(), 1, 1e-5) << c.name << " " << normal_method_name(m);
      }
    }
  }
}

TEST(SnowNormalsTest, CornersOfATwoByTwoGridUseTheOnePairTheyHave) {
  // A saddle: each corner's single available pair gives the plane through its two
  // neighbours, so the four corners all differ.
  const HeightGrid g = grid_of(2, 2, 1.0, [](double x, double z) { return x * z; });
  const auto n = vertex_normals(g, NormalMethod::Paired, Pattern::Paper);
  EXPECT_NEAR((n[0] - Eigen::Vector3f(0, 1, 0)).norm(), 0, 1e-6);              // (0,0): right and down are flat
  EXPECT_NEAR((n[3] - Eigen::Vector3f(-1, 1, -1).normalized()).norm(), 0, 1e-6);  // (1,1): left and up rise
}

TEST(SnowNormalsTest, NamesRoundTripAndUnknownNamesAreRefused) {
  for (NormalMethod m : kMethods) EXPECT_EQ(parse_normal_method(normal_method_name(m)), m);
  for (Pattern p : kPatterns) EXPECT_EQ(parse_pattern(pattern_name(p)), p);
  EXPECT_FALSE(parse_normal_method("gouraud").has_value());
  EXPECT_FALSE(parse_pattern("random").has_value());
}

}  // namespace
}  // namespace aquapool::render::snow
