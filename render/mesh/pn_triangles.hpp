#pragma once
// Curved PN triangles (Vlachos, Peters, Boyd & Mitchell, I3D 2001): each triangle with
// its three vertex normals becomes a cubic Bézier patch whose edge control points are
// the corners pushed 1/3 along the edge and projected into the corner's tangent plane,
// and whose centre point is lifted half again from the edge points' mean; normals vary
// quadratically, their edge coefficients reflected about the edge's perpendicular
// plane so an inflected edge shades as one. What the curvilinear patch
// (curvilinear.hpp) is compared with in the accuracy report: a cubic against a
// quadratic, at the same triangle count.
//
// The edge control points depend only on the edge's two vertices and normals, so two
// triangles sharing an edge agree along it. A zero or non-finite vertex normal makes its
// corner's control points the flat ones (the corner's tangent plane is unknown); a
// zero-length edge keeps its corner's normal at the edge's middle.

#include <cstdint>

#include <Eigen/Core>

#include "render/mesh/triangle_mesh.hpp"

namespace aquapool::render::mesh {

// The patch point at barycentric (u, v, w) of the triangle (p1, p2, p3) with normals
// (n1, n2, n3); u + v + w = 1, u weighs p1.
Eigen::Vector3d pn_point(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3,
                         const Eigen::Vector3d& n1, const Eigen::Vector3d& n2, const Eigen::Vector3d& n3, double u,
                         double v, double w);

// Replaces every triangle by (2^level)² triangles on its PN patch, normals from the
// quadratic normal field. level 0 returns the mesh unchanged. Throws MeshError for a
// level above kMaxPatchLevel or a result above kMaxMeshTriangles.
TriangleMesh subdivide_pn(const TriangleMesh& mesh, std::uint32_t level);

}  // namespace aquapool::render::mesh
