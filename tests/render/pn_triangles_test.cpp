// PN triangles: corners kept, a flat triangle with its face normal stays flat, edge
// control points in the corners' tangent planes, shared edges agree, degenerate
// normals fall back to the flat patch, and the refined torus approaches the analytic
// one (the reference of the accuracy report's PN rows, tested in curvilinear_test).

#include "render/mesh/pn_triangles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "render/mesh/patch_tessellation.hpp"
#include "render/mesh/torus.hpp"

namespace aquapool::render::mesh {
namespace {

using Eigen::Vector3d;

const Vector3d kP1(0, 0, 0), kP2(1, 0, 0), kP3(0.3, 0.9, 0);

TEST(PnTrianglesTest, CornersAreKept) {
  const Vector3d n1 = Vector3d(0.2, 0.1, 1).normalized(), n2 = Vector3d(-0.3, 0, 1).normalized(),
                 n3 = Vector3d(0, -0.4, 1).normalized();
  EXPECT_LT((pn_point(kP1, kP2, kP3, n1, n2, n3, 1, 0, 0) - kP1).norm(), 1e-15);
  EXPECT_LT((pn_point(kP1, kP2, kP3, n1, n2, n3, 0, 1, 0) - kP2).norm(), 1e-15);
  EXPECT_LT((pn_point(kP1, kP2, kP3, n1, n2, n3, 0, 0, 1) - kP3).norm(), 1e-15);
}

TEST(PnTrianglesTest, FlatTriangleWithItsFaceNormalStaysFlat) {
  const Vector3d n = Vector3d::UnitZ();
  for (double u : {0.1, 1.0 / 3, 0.6}) {
    for (double v : {0.1, 0.3}) {
      const double w = 1 - u - v;
      const Vector3d p = pn_point(kP1, kP2, kP3, n, n, n, u, v, w);
      EXPECT_LT((p - (u * kP1 + v * kP2 + w * kP3)).norm(), 1e-14) << u << " " << v;
    }
  }
}

// Normals that all lean out of the plane, as on a sphere: the patch bulges towards them.
TEST(PnTrianglesTest, PatchBulgesTowardsTheNormals) {
  const Vector3d centre(0.43, 0.3, -1);  // below the triangle
  const Vector3d n1 = (kP1 - centre).normalized(), n2 = (kP2 - centre).normalized(), n3 = (kP3 - centre).normalized();
  const Vector3d mid = pn_point(kP1, kP2, kP3, n1, n2, n3, 1.0 / 3, 1.0 / 3, 1.0 / 3);
  EXPECT_GT(mid.z(), 0.01);
}

TEST(PnTrianglesTest, ZeroOrNonFiniteNormalsGiveTheFlatPatch) {
  const Vector3d nan(std::nan(""), 0, 0);
  for (const Vector3d& bad : {Vector3d::Zero().eval(), nan}) {
    const Vector3d p = pn_point(kP1, kP2, kP3, bad, bad, bad, 0.2, 0.5, 0.3);
    EXPECT_LT((p - (0.2 * kP1 + 0.5 * kP2 + 0.3 * kP3)).norm(), 1e-14);
  }
}

TEST(PnTrianglesTest, TrianglesSharingAnEdgeAgreeAlongIt) {
  const Vector3d p4(0.8, -0.7, 0.1);
  const Vector3d n1 = Vector3d(0.2, 0.1, 1).normalized(), n2 = Vector3d(-0.3, 0, 1).normalized(),
                 n3 = Vector3d(0, -0.4, 1).normalized(), n4 = Vector3d(0.1, 0.5, 1).normalized();
  for (double t : {0.2, 0.5, 0.7}) {
    // Edge P1–P2 from the triangle (P1, P2, P3) and from (P2, P1, P4).
    const Vector3d a = pn_point(kP1, kP2, kP3, n1, n2, n3, 1 - t, t, 0);
    const Vector3d b = pn_point(kP2, kP1, p4, n2, n1, n4, t, 1 - t, 0);
    EXPECT_LT((a - b).norm(), 1e-14) << t;
  }
}

TEST(PnTrianglesTest, SubdividedTorusApproachesTheAnalyticSurface) {
  const TorusShape shape{0.7, 0.3, 16, 8};
  const TriangleMesh coarse = make_torus(shape);
  double previous = 1e9;
  for (std::uint32_t level = 1; level <= 3; ++level) {
    const TriangleMesh refined = subdivide_pn(coarse, level);
    ASSERT_EQ(refined.triangle_count(), coarse.triangle_count() << (2 * level));
    // The drawn facets' error: their corners and centroids, as the contour shows it.
    double worst = 0;
    for (std::size_t t = 0; t < refined.triangle_count(); ++t) {
      Vector3d centroid = Vector3d::Zero();
      for (std::size_t k = 0; k < 3; ++k) {
        const Vector3d p = refined.positions[refined.indices[3 * t + k]].cast<double>();
        worst = std::max(worst, torus_distance(shape, p));
        centroid += p / 3;
      }
      worst = std::max(worst, torus_distance(shape, centroid));
    }
    for (const auto& n : refined.normals) ASSERT_NEAR(n.norm(), 1.0f, 1e-5f);
    EXPECT_LT(worst, previous) << "level " << level;
    previous = worst;
  }
  EXPECT_LT(previous, 0.05 * shape.minor_radius);
}

TEST(PnTrianglesTest, LevelZeroIsTheMeshAsLoadedAndTooDeepIsAnError) {
  const TriangleMesh torus = make_torus({});
  EXPECT_EQ(subdivide_pn(torus, 0).indices, torus.indices);
  try {
    subdivide_pn(torus, kMaxPatchLevel + 1);
    ADD_FAILURE() << "accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("PN triangle level"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aquapool::render::mesh
