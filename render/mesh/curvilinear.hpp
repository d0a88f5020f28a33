#pragma once
// Quadratic curvilinear triangles (Barrera, Hast & Bengtsson, SIGRAD 2002): each edge
// P1→P2 with unit normals N1, N2 becomes the symmetric near-least-square-acceleration
// quadratic f3 (eq. 38), built from the Gram–Schmidt tangents T1 = N2 − N1(N1·N2),
// T2 = −N1 + N2(N1·N2) (eq. 1–2). αβT1 and α′β′T2 (eq. 22–23, 36–37) are used in their
// reduced form, the projections of P = P2 − P1 on T1 and T2 (eq. 42–43), which needs no
// division by T1·T2: perpendicular normals (T1·T2 = 0) are a regular case, not a
// singular one. A triangle is the six-point quadratic patch through its corners and
// its three edge midpoints f3(½) (§3).
//
// The paper's two one-sided curves are here too, to compare: f1 (eq. 24) leaves P1
// along T1 and meets T2 at P2 only as well as least squares allow, f2 (eq. 35) the
// other way round; f3 is their mean. An edge is taken from its lower vertex index to
// its higher, so both triangles on it bend it alike whichever curve is used.
//
// Fallback, documented and tested: when N1 and N2 are (nearly) parallel or opposite
// (|T|² < kParallelTolerance), or a normal is zero or non-finite, the edge is the
// straight line, as the paper prescribes for θ ≈ 0. A zero-length edge gives its point.

#include <cstdint>

#include <Eigen/Core>

#include "render/mesh/patch_tessellation.hpp"
#include "render/mesh/triangle_mesh.hpp"

namespace aquapool::render::mesh {

inline constexpr double kParallelTolerance = 1e-10;  // on |T|² = sin²θ
inline constexpr std::uint32_t kMaxCurvilinearLevel = kMaxPatchLevel;

enum class EdgeCurve { F1, F2, F3 };
const char* edge_curve_name(EdgeCurve curve);  // "f1", "f2", "f3"

// f3(t) (or f1, f2) of the edge P1→P2; t in [0, 1].
Eigen::Vector3d curvilinear_edge_point(const Eigen::Vector3d& p1, const Eigen::Vector3d& n1,
                                       const Eigen::Vector3d& p2, const Eigen::Vector3d& n2, double t,
                                       EdgeCurve curve = EdgeCurve::F3);

// Whether the edge takes the straight-line fallback.
bool edge_is_linear(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2);

// Replaces every triangle by (2^level)² triangles whose vertices lie on its quadratic
// patch; normals are the corners' normals interpolated and renormalized. level 0 returns
// the mesh unchanged. Throws MeshError for a level above kMaxCurvilinearLevel or a
// result above kMaxMeshTriangles (mesh_file.hpp).
TriangleMesh subdivide_curvilinear(const TriangleMesh& mesh, std::uint32_t level, EdgeCurve curve = EdgeCurve::F3);

}  // namespace aquapool::render::mesh
