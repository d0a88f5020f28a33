#include "render/mesh/curvilinear.hpp"

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace aquapool::render::mesh {

namespace {

bool unit(const Eigen::Vector3d& n, Eigen::Vector3d& out) {
  const double length = n.norm();
  if (!std::isfinite(length) || length < 1e-12) return false;
  out = n / length;
  return true;
}

// The quadratic f(t) = A t² + B t + P1: f3 of eq. 38, f1 of eq. 24, f2 of eq. 35,
// with αβT1 = proj_T1 P and α′β′T2 = proj_T2 P (eq. 42–43).
struct Quadratic {
  Eigen::Vector3d a, b, p1;
};

Quadratic edge_curve(const Eigen::Vector3d& p1, const Eigen::Vector3d& n1_in, const Eigen::Vector3d& p2,
                     const Eigen::Vector3d& n2_in, EdgeCurve curve) {
  const Eigen::Vector3d p = p2 - p1;
  Eigen::Vector3d n1, n2;
  if (!unit(n1_in, n1) || !unit(n2_in, n2)) return {Eigen::Vector3d::Zero(), p, p1};
  const double c = n1.dot(n2);
  const Eigen::Vector3d t1 = n2 - n1 * c, t2 = -n1 + n2 * c;
  const double t11 = t1.squaredNorm(), t22 = t2.squaredNorm();
  if (t11 < kParallelTolerance || t22 < kParallelTolerance) return {Eigen::Vector3d::Zero(), p, p1};
  const Eigen::Vector3d u1 = (p.dot(t1) / t11) * t1, u2 = (p.dot(t2) / t22) * t2;
  switch (curve) {
    case EdgeCurve::F1: return {p - u1, u1, p1};
    case EdgeCurve::F2: return {u2 - p, 2 * p - u2, p1};
    case EdgeCurve::F3: break;
  }
  return {(u2 - u1) / 2, p + (u1 - u2) / 2, p1};
}

}  // namespace

const char* edge_curve_name(EdgeCurve curve) {
  switch (curve) {
    case EdgeCurve::F1: return "f1";
    case EdgeCurve::F2: return "f2";
    case EdgeCurve::F3: return "f3";
  }
  return "unknown";
}

bool edge_is_linear(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2) {
  return edge_curve(Eigen::Vector3d::Zero(), n1, Eigen::Vector3d::UnitX(), n2, EdgeCurve::F3).a.isZero(0.0);
}

Eigen::Vector3d curvilinear_edge_point(const Eigen::Vector3d& p1, const Eigen::Vector3d& n1,
                                       const Eigen::Vector3d& p2, const Eigen::Vector3d& n2, double t,
                                       EdgeCurve curve) {
  const Quadratic f = edge_curve(p1, n1, p2, n2, curve);
  return f.a * (t * t) + f.b * t + f.p1;
}

TriangleMesh subdivide_curvilinear(const TriangleMesh& mesh, std::uint32_t level, EdgeCurve curve) {
  check_patch_level(mesh, level, "curvilinear");
  if (level == 0) return mesh;
  // Each edge's midpoint (the quadratic's control point) is computed once and shared by
  // both triangles on that edge, so they bend it alike and their points along it agree
  // up to rounding.
  std::map<std::pair<std::uint32_t, std::uint32_t>, Eigen::Vector3d> midpoints;
  const auto midpoint = [&](std::uint32_t i, std::uint32_t j) {
    const auto key = std::minmax(i, j);
    auto it = midpoints.find(key);
    if (it == midpoints.end()) {
      const Eigen::Vector3d m = curvilinear_edge_point(mesh.positions[key.first].cast<double>(),
                                                       mesh.normals[key.first].cast<double>(),
                                                       mesh.positions[key.second].cast<double>(),
                                                       mesh.normals[key.second].cast<double>(), 0.5, curve);
      it = midpoints.emplace(key, m).first;
    }
    return it->second;
  };
  std::vector<std::array<Eigen::Vector3d, 3>> triangle_midpoints(mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t i1 = mesh.indices[3 * t], i2 = mesh.indices[3 * t + 1], i3 = mesh.indices[3 * t + 2];
    triangle_midpoints[t] = {midpoint(i1, i2), midpoint(i2, i3), midpoint(i1, i3)};
  }
  return tessellate_patches(mesh, level, [&](std::size_t t, double u, double v, double w) {
    const std::uint32_t i1 = mesh.indices[3 * t], i2 = mesh.indices[3 * t + 1], i3 = mesh.indices[3 * t + 2];
    const Eigen::Vector3d p1 = mesh.positions[i1].cast<double>(), p2 = mesh.positions[i2].cast<double>(),
                          p3 = mesh.positions[i3].cast<double>();
    const auto& [m12, m23, m13] = triangle_midpoints[t];
    // The six-point quadratic patch: the corners' and midpoints' quadratic Lagrange basis.
    const Eigen::Vector3d p = p1 * (u * (2 * u - 1)) + p2 * (v * (2 * v - 1)) + p3 * (w * (2 * w - 1)) +
                              m12 * (4 * u * v) + m23 * (4 * v * w) + m13 * (4 * u * w);
    const Eigen::Vector3d normal = u * mesh.normals[i1].cast<double>() + v * mesh.normals[i2].cast<double>() +
                                   w * mesh.normals[i3].cast<double>();
    return std::pair{p, normal};
  });
}

}  // namespace aquapool::render::mesh
