#include "render/mesh/pn_triangles.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "render/mesh/patch_tessellation.hpp"

namespace aquapool::render::mesh {

namespace {

// A unit normal, or zero when there is none to take (zero, non-finite).
Eigen::Vector3d unit_or_zero(const Eigen::Vector3d& n) {
  const double length = n.norm();
  if (!std::isfinite(length) || length < 1e-12) return Eigen::Vector3d::Zero();
  return n / length;
}

// b_ij: the control point a third of the way from pi to pj, projected into pi's
// tangent plane (w_ij = (pj − pi)·ni).
Eigen::Vector3d edge_control(const Eigen::Vector3d& pi, const Eigen::Vector3d& pj, const Eigen::Vector3d& ni) {
  return (2 * pi + pj - (pj - pi).dot(ni) * ni) / 3;
}

// n_ij: the mean of the two normals reflected about the plane perpendicular to the
// edge, v_ij = 2 (pj − pi)·(ni + nj) / |pj − pi|².
Eigen::Vector3d edge_normal(const Eigen::Vector3d& pi, const Eigen::Vector3d& pj, const Eigen::Vector3d& ni,
                            const Eigen::Vector3d& nj) {
  const Eigen::Vector3d d = pj - pi;
  const double length2 = d.squaredNorm();
  if (!(length2 > 0)) return unit_or_zero(ni + nj);
  return unit_or_zero(ni + nj - (2 * d.dot(ni + nj) / length2) * d);
}

struct Patch {
  Eigen::Vector3d b300, b030, b003, b210, b120, b021, b012, b102, b201, b111;
  Eigen::Vector3d n200, n020, n002, n110, n011, n101;
};

Patch make_patch(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3,
                 const Eigen::Vector3d& n1_in, const Eigen::Vector3d& n2_in, const Eigen::Vector3d& n3_in) {
  const Eigen::Vector3d n1 = unit_or_zero(n1_in), n2 = unit_or_zero(n2_in), n3 = unit_or_zero(n3_in);
  Patch c;
  c.b300 = p1;
  c.b030 = p2;
  c.b003 = p3;
  c.b210 = edge_control(p1, p2, n1);
  c.b120 = edge_control(p2, p1, n2);
  c.b021 = edge_control(p2, p3, n2);
  c.b012 = edge_control(p3, p2, n3);
  c.b102 = edge_control(p3, p1, n3);
  c.b201 = edge_control(p1, p3, n1);
  const Eigen::Vector3d e = (c.b210 + c.b120 + c.b021 + c.b012 + c.b102 + c.b201) / 6;
  const Eigen::Vector3d centre = (p1 + p2 + p3) / 3;
  c.b111 = e + (e - centre) / 2;
  c.n200 = n1;
  c.n020 = n2;
  c.n002 = n3;
  c.n110 = edge_normal(p1, p2, n1, n2);
  c.n011 = edge_normal(p2, p3, n2, n3);
  c.n101 = edge_normal(p3, p1, n3, n1);
  return c;
}

Eigen::Vector3d point_of(const Patch& c, double u, double v, double w) {
  return c.b300 * (u * u * u) + c.b030 * (v * v * v) + c.b003 * (w * w * w) + c.b210 * (3 * u * u * v) +
         c.b120 * (3 * u * v * v) + c.b201 * (3 * u * u * w) + c.b021 * (3 * v * v * w) + c.b102 * (3 * u * w * w) +
         c.b012 * (3 * v * w * w) + c.b111 * (6 * u * v * w);
}

Eigen::Vector3d normal_of(const Patch& c, double u, double v, double w) {
  return c.n200 * (u * u) + c.n020 * (v * v) + c.n002 * (w * w) + c.n110 * (u * v) + c.n011 * (v * w) +
         c.n101 * (u * w);
}

}  // namespace

Eigen::Vector3d pn_point(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3,
                         const Eigen::Vector3d& n1, const Eigen::Vector3d& n2, const Eigen::Vector3d& n3, double u,
                         double v, double w) {
  return point_of(make_patch(p1, p2, p3, n1, n2, n3), u, v, w);
}

TriangleMesh subdivide_pn(const TriangleMesh& mesh, std::uint32_t level) {
  check_patch_level(mesh, level, "PN triangle");
  if (level == 0) return mesh;
  std::vector<Patch> patches;
  patches.reserve(mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t i1 = mesh.indices[3 * t], i2 = mesh.indices[3 * t + 1], i3 = mesh.indices[3 * t + 2];
    patches.push_back(make_patch(mesh.positions[i1].cast<double>(), mesh.positions[i2].cast<double>(),
                                 mesh.positions[i3].cast<double>(), mesh.normals[i1].cast<double>(),
                                 mesh.normals[i2].cast<double>(), mesh.normals[i3].cast<double>()));
  }
  return tessellate_patches(mesh, level, [&](std::size_t t, double u, double v, double w) {
    return std::pair{point_of(patches[t], u, v, w), normal_of(patches[t], u, v, w)};
  });
}

}  // namespace aquapool::render::mesh
