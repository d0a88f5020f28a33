#include "render/mesh/curvilinear.hpp"

#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "render/mesh/mesh_file.hpp"

namespace aquapool::render::mesh {

namespace {

bool unit(const Eigen::Vector3d& n, Eigen::Vector3d& out) {
  const double length = n.norm();
  if (!std::isfinite(length) || length < 1e-12) return false;
  out = n / length;
  return true;
}

// The quadratic f3(t) = A t² + B t + P1 of eq. 38, with αβT1 = proj_T1 P and
// α′β′T2 = proj_T2 P (eq. 42–43).
struct EdgeCurve {
  Eigen::Vector3d a, b, p1;
};

EdgeCurve edge_curve(const Eigen::Vector3d& p1, const Eigen::Vector3d& n1_in, const Eigen::Vector3d& p2,
                     const Eigen::Vector3d& n2_in) {
  const Eigen::Vector3d p = p2 - p1;
  Eigen::Vector3d n1, n2;
  if (!unit(n1_in, n1) || !unit(n2_in, n2)) return {Eigen::Vector3d::Zero(), p, p1};
  const double c = n1.dot(n2);
  const Eigen::Vector3d t1 = n2 - n1 * c, t2 = -n1 + n2 * c;
  const double t11 = t1.squaredNorm(), t22 = t2.squaredNorm();
  if (t11 < kParallelTolerance || t22 < kParallelTolerance) return {Eigen::Vector3d::Zero(), p, p1};
  const Eigen::Vector3d u1 = (p.dot(t1) / t11) * t1, u2 = (p.dot(t2) / t22) * t2;
  return {(u2 - u1) / 2, p + (u1 - u2) / 2, p1};
}

}  // namespace

bool edge_is_linear(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2) {
  return edge_curve(Eigen::Vector3d::Zero(), n1, Eigen::Vector3d::UnitX(), n2).a.isZero(0.0);
}

Eigen::Vector3d curvilinear_edge_point(const Eigen::Vector3d& p1, const Eigen::Vector3d& n1,
                                       const Eigen::Vector3d& p2, const Eigen::Vector3d& n2, double t) {
  const EdgeCurve f = edge_curve(p1, n1, p2, n2);
  return f.a * (t * t) + f.b * t + f.p1;
}

TriangleMesh subdivide_curvilinear(const TriangleMesh& mesh, std::uint32_t level) {
  if (level > kMaxCurvilinearLevel) {
    throw MeshError("curvilinear level must be in 0.." + std::to_string(kMaxCurvilinearLevel) + ", got " +
                    std::to_string(level));
  }
  if (level == 0) return mesh;
  const std::uint32_t n = 1u << level;
  if (mesh.triangle_count() * n * n > kMaxMeshTriangles) {
    throw MeshError("curvilinear level " + std::to_string(level) + " would make " +
                    std::to_string(mesh.triangle_count() * n * n) + " triangles, more than " +
                    std::to_string(kMaxMeshTriangles));
  }
  TriangleMesh out;
  // Each edge's midpoint (the quadratic's control point) is computed once and shared by
  // both triangles on that edge, so they bend it alike and their points along it agree
  // up to rounding. Each triangle still emits its own copies of those points: the
  // output shares no vertices between triangles, and is closed only to rounding.
  std::map<std::pair<std::uint32_t, std::uint32_t>, Eigen::Vector3d> midpoints;
  const auto midpoint = [&](std::uint32_t i, std::uint32_t j) {
    const auto key = std::minmax(i, j);
    auto it = midpoints.find(key);
    if (it == midpoints.end()) {
      const Eigen::Vector3d m = curvilinear_edge_point(mesh.positions[key.first].cast<double>(),
                                                       mesh.normals[key.first].cast<double>(),
                                                       mesh.positions[key.second].cast<double>(),
                                                       mesh.normals[key.second].cast<double>(), 0.5);
      it = midpoints.emplace(key, m).first;
    }
    return it->second;
  };
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t i1 = mesh.indices[3 * t], i2 = mesh.indices[3 * t + 1], i3 = mesh.indices[3 * t + 2];
    const Eigen::Vector3d p1 = mesh.positions[i1].cast<double>(), p2 = mesh.positions[i2].cast<double>(),
                          p3 = mesh.positions[i3].cast<double>();
    const Eigen::Vector3d n1 = mesh.normals[i1].cast<double>(), n2 = mesh.normals[i2].cast<double>(),
                          n3 = mesh.normals[i3].cast<double>();
    const Eigen::Vector3d m12 = midpoint(i1, i2), m23 = midpoint(i2, i3), m13 = midpoint(i1, i3);
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    // Row r holds r + 1 points from the P1 corner towards the P2–P3 edge.
    for (std::uint32_t r = 0; r <= n; ++r) {
      for (std::uint32_t k = 0; k <= r; ++k) {
        const double v = static_cast<double>(r - k) / n, w = static_cast<double>(k) / n, u = 1 - v - w;
        const Eigen::Vector3d p = p1 * (u * (2 * u - 1)) + p2 * (v * (2 * v - 1)) + p3 * (w * (2 * w - 1)) +
                                  m12 * (4 * u * v) + m23 * (4 * v * w) + m13 * (4 * u * w);
        Eigen::Vector3d normal = u * n1 + v * n2 + w * n3, unit_normal;
        if (!unit(normal, unit_normal)) unit_normal = Eigen::Vector3d::UnitY();
        out.positions.push_back(p.cast<float>());
        out.normals.push_back(unit_normal.cast<float>());
      }
    }
    const auto at = [&](std::uint32_t r, std::uint32_t k) { return base + r * (r + 1) / 2 + k; };
    for (std::uint32_t r = 0; r < n; ++r) {
      for (std::uint32_t k = 0; k <= r; ++k) {
        out.indices.insert(out.indices.end(), {at(r, k), at(r + 1, k), at(r + 1, k + 1)});
        if (k < r) out.indices.insert(out.indices.end(), {at(r, k), at(r + 1, k + 1), at(r, k + 1)});
      }
    }
  }
  return out;
}

}  // namespace aquapool::render::mesh
