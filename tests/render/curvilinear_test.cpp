// Quadratic curvilinear triangles: the edge curve on circles, its degenerate inputs
// (equal, opposite, perpendicular and zero normals, zero-length edges), and the
// subdivided torus against the analytic one.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "render/mesh/curvilinear.hpp"
#include "render/mesh/torus.hpp"

namespace aquapool::render::mesh {
namespace {

using Eigen::Vector3d;

Vector3d on_circle(double angle) { return {std::cos(angle), std::sin(angle), 0}; }

// The straight chord misses the unit circle by 1 − cos(θ/2) ≈ θ²/8 at its midpoint; f3(½)
// misses by O(θ⁴): halving the arc divides the error by about 16.
TEST(CurvilinearTest, ArcMidpointLiesOnTheCircleToFourthOrder) {
  double previous = 0;
  for (double theta : {0.4, 0.2, 0.1}) {
    const Vector3d m = curvilinear_edge_point(on_circle(0), on_circle(0), on_circle(theta), on_circle(theta), 0.5);
    const double error = std::abs(m.norm() - 1);
    EXPECT_LT(error, 0.05 * (1 - std::cos(theta / 2))) << theta;
    if (previous > 0) {
      EXPECT_LT(error, previous / 12) << theta;
    }
    previous = error;
    EXPECT_NEAR(std::atan2(m.y(), m.x()), theta / 2, 1e-12);
  }
}

TEST(CurvilinearTest, CurveInterpolatesTheEndpointsAndIsSymmetric) {
  const Vector3d p1(0.1, 0.2, 0.3), p2(1.0, -0.4, 0.2);
  const Vector3d n1 = Vector3d(0.2, 1, 0.1).normalized(), n2 = Vector3d(-0.3, 0.8, 0.5).normalized();
  EXPECT_LT((curvilinear_edge_point(p1, n1, p2, n2, 0) - p1).norm(), 1e-15);
  EXPECT_LT((curvilinear_edge_point(p1, n1, p2, n2, 1) - p2).norm(), 1e-14);
  for (double t : {0.25, 0.5, 0.8}) {
    EXPECT_LT((curvilinear_edge_point(p1, n1, p2, n2, t) - curvilinear_edge_point(p2, n2, p1, n1, 1 - t)).norm(), 1e-14);
  }
}

TEST(CurvilinearTest, DegenerateNormalsFallBackToTheStraightEdge) {
  const Vector3d p1(0, 0, 0), p2(1, 0.5, 0), straight = (p1 + p2) / 2;
  const Vector3d up(0, 0, 1);
  const struct {
    const char* name;
    Vector3d n1, n2;
  } cases[] = {
      {"equal normals", up, up},
      {"opposite normals", up, -up},
      {"nearly parallel", up, Vector3d(1e-7, 0, 1).normalized()},
      {"zero normal", Vector3d::Zero(), up},
      {"NaN normal", Vector3d(std::nan(""), 0, 1), up},
  };
  for (const auto& c : cases) {
    EXPECT_TRUE(edge_is_linear(c.n1, c.n2)) << c.name;
    const Vector3d m = curvilinear_edge_point(p1, c.n1, p2, c.n2, 0.5);
    ASSERT_TRUE(m.allFinite()) << c.name;
    EXPECT_LT((m - straight).norm(), 1e-12) << c.name;
  }
}

// T1·T2 = c(1 − c²) vanishes for perpendicular normals: α = 0 and β = ∞ in eq. 22–23,
// but their product is the projection of eq. 42, which stays finite.
TEST(CurvilinearTest, PerpendicularNormalsGiveAFiniteBulgingCurve) {
  EXPECT_FALSE(edge_is_linear(Vector3d::UnitX(), Vector3d::UnitY()));
  const Vector3d m = curvilinear_edge_point(Vector3d::UnitX(), Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitY(), 0.5);
  EXPECT_LT((m - Vector3d(0.625, 0.625, 0)).norm(), 1e-15);
}

TEST(CurvilinearTest, ZeroLengthEdgeStaysAtItsPoint) {
  const Vector3d p(0.3, 0.3, 0.3);
  for (double t : {0.0, 0.5, 1.0}) {
    EXPECT_LT((curvilinear_edge_point(p, Vector3d::UnitX(), p, Vector3d::UnitY(), t) - p).norm(), 1e-15);
  }
}

// The largest distance from the analytic torus over the corners and the centroid of
// every drawn triangle: the flat facets' error, which is what the contour shows.
double worst_deviation(const TorusShape& shape, const TriangleMesh& mesh) {
  double worst = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    Vector3d centroid = Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Vector3d p = mesh.positions[mesh.indices[3 * t + static_cast<std::size_t>(k)]].cast<double>();
      worst = std::max(worst, torus_distance(shape, p));
      centroid += p / 3;
    }
    worst = std::max(worst, torus_distance(shape, centroid));
  }
  return worst;
}

// The refined mesh converges to the quadratic patches, not to the torus: each level
// is closer, and level 3 is under half the flat facets' error.
// The reference every subdivision is measured against (here and in aquapool-bench
// accuracy): distances from the torus (axis y) that are known in closed form.
TEST(CurvilinearTest, TorusDistanceIsExactWhereTheDistanceIsKnown) {
  const TorusShape shape{0.7, 0.3, 16, 8};
  const struct {
    Eigen::Vector3d p;
    double distance;
  } cases[] = {
      {{1.0, 0, 0}, 0.0},                 // outer equator
      {{0, 0, -0.4}, 0.0},                // inner equator, another azimuth
      {{0.7, 0.3, 0}, 0.0},               // top of the tube
      {{0, 0, 0}, 0.4},                   // the centre: 0.7 − 0.3
      {{0, 0.5, 0}, std::hypot(0.7, 0.5) - 0.3},  // on the axis
      {{0.7, 0, 0}, 0.3},                 // the tube's core circle
      {{0.6 * std::cos(1.0), 0, 0.6 * std::sin(1.0)}, 0.2},  // inside the tube
      {{1.5, 0, 0}, 0.5},                 // outside
  };
  for (const auto& c : cases) EXPECT_NEAR(torus_distance(shape, c.p), c.distance, 1e-12) << c.p.transpose();
}

TEST(CurvilinearTest, SubdividedTorusApproachesTheAnalyticSurface) {
  const TorusShape shape{0.7, 0.3, 16, 8};
  const TriangleMesh coarse = make_torus(shape);
  const double flat = worst_deviation(shape, coarse);
  double previous = flat;
  for (std::uint32_t level = 1; level <= 3; ++level) {
    const TriangleMesh refined = subdivide_curvilinear(coarse, level);
    EXPECT_EQ(refined.triangle_count(), coarse.triangle_count() << (2 * level));
    for (const auto& n : refined.normals) ASSERT_NEAR(n.norm(), 1.0f, 1e-5f);
    const double deviation = worst_deviation(shape, refined);
    EXPECT_LT(deviation, previous) << "level " << level;
    previous = deviation;
  }
  EXPECT_LT(previous, 0.5 * flat);
}

TEST(CurvilinearTest, LevelZeroIsTheMeshAsLoadedAndTooDeepIsAnError) {
  const TriangleMesh torus = make_torus({});
  const TriangleMesh same = subdivide_curvilinear(torus, 0);
  EXPECT_EQ(same.indices, torus.indices);
  EXPECT_EQ(same.positions.size(), torus.positions.size());
  EXPECT_THROW(subdivide_curvilinear(torus, kMaxCurvilinearLevel + 1), MeshError);
}

// The paper's one-sided curves (eq. 24, 35): f1 leaves P1 along T1, f2 arrives at P2
// along T2, both interpolate the ends, and f3 (eq. 38) is their mean.
TEST(CurvilinearTest, OneSidedCurvesMeetTheirTangentAndAverageToF3) {
  const Vector3d p1(0.2, 0.1, 0), p2(1, 0.4, 0.3);
  const Vector3d n1 = Vector3d(0.1, 1, 0.2).normalized(), n2 = Vector3d(-0.4, 0.9, 0.1).normalized();
  const Vector3d t1 = n2 - n1 * n1.dot(n2), t2 = -n1 + n2 * n1.dot(n2);
  constexpr double h = 1e-6;
  const auto at = [&](double t, EdgeCurve curve) { return curvilinear_edge_point(p1, n1, p2, n2, t, curve); };
  for (EdgeCurve curve : {EdgeCurve::F1, EdgeCurve::F2, EdgeCurve::F3}) {
    EXPECT_LT((at(0, curve) - p1).norm(), 1e-15) << edge_curve_name(curve);
    EXPECT_LT((at(1, curve) - p2).norm(), 1e-14) << edge_curve_name(curve);
  }
  const Vector3d start_f1 = (at(h, EdgeCurve::F1) - at(0, EdgeCurve::F1)) / h;
  EXPECT_NEAR(start_f1.normalized().cross(t1.normalized()).norm(), 0, 1e-5);
  const Vector3d end_f2 = (at(1, EdgeCurve::F2) - at(1 - h, EdgeCurve::F2)) / h;
  EXPECT_NEAR(end_f2.normalized().cross(t2.normalized()).norm(), 0, 1e-5);
  for (double t : {0.25, 0.5, 0.8}) {
    EXPECT_LT(((at(t, EdgeCurve::F1) + at(t, EdgeCurve::F2)) / 2 - at(t, EdgeCurve::F3)).norm(), 1e-14) << t;
  }
}

TEST(CurvilinearTest, EveryEdgeCurveStaysCloseToTheTorus) {
  // f1 and f2 each meet a tangent at one end only; on the torus all three still beat
  // the flat facets.
  const TorusShape shape{0.7, 0.3, 16, 8};
  const TriangleMesh coarse = make_torus(shape);
  const double flat = worst_deviation(shape, coarse);
  for (EdgeCurve curve : {EdgeCurve::F1, EdgeCurve::F2, EdgeCurve::F3}) {
    EXPECT_LT(worst_deviation(shape, subdivide_curvilinear(coarse, 2, curve)), flat) << edge_curve_name(curve);
  }
}

TEST(CurvilinearTest, ImpossibleTorusIsAnError) {
  EXPECT_THROW(make_torus({0.3, 0.7, 12, 6}), MeshError);
  EXPECT_THROW(make_torus({0.7, 0.3, 2, 6}), MeshError);
  EXPECT_THROW(make_torus({0.7, 0.0, 12, 6}), MeshError);
}

}  // namespace
}  // namespace aquapool::render::mesh
