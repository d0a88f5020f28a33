#include "render/mesh/torus.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace aquapool::render::mesh {

TriangleMesh make_torus(const TorusShape& s) {
  if (!(s.minor_radius > 0 && s.minor_radius < s.major_radius && std::isfinite(s.major_radius))) {
    throw MeshError("torus: need 0 < minor_radius < major_radius, got minor " + std::to_string(s.minor_radius) +
                    ", major " + std::to_string(s.major_radius));
  }
  for (std::uint32_t n : {s.major_segments, s.minor_segments}) {
    if (n < 3 || n > 4096) throw MeshError("torus: segment counts must be in 3..4096, got " + std::to_string(n));
  }
  TriangleMesh mesh;
  const double two_pi = 2 * std::numbers::pi;
  for (std::uint32_t i = 0; i < s.major_segments; ++i) {
    const double u = two_pi * i / s.major_segments;
    const Eigen::Vector3d radial(std::cos(u), 0, std::sin(u));
    for (std::uint32_t j = 0; j < s.minor_segments; ++j) {
      const double v = two_pi * j / s.minor_segments;
      const Eigen::Vector3d normal = std::cos(v) * radial + std::sin(v) * Eigen::Vector3d::UnitY();
      mesh.positions.push_back((s.major_radius * radial + s.minor_radius * normal).cast<float>());
      mesh.normals.push_back(normal.cast<float>());
    }
  }
  const auto index = [&](std::uint32_t i, std::uint32_t j) {
    return (i % s.major_segments) * s.minor_segments + (j % s.minor_segments);
  };
  for (std::uint32_t i = 0; i < s.major_segments; ++i) {
    for (std::uint32_t j = 0; j < s.minor_segments; ++j) {
      const std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      mesh.indices.insert(mesh.indices.end(), {a, d, b, b, d, c});
    }
  }
  return mesh;
}

double torus_distance(const TorusShape& s, const Eigen::Vector3d& p) {
  const double ring = std::hypot(p.x(), p.z()) - s.major_radius;
  return std::abs(std::hypot(ring, p.y()) - s.minor_radius);
}

}  // namespace aquapool::render::mesh
