#pragma once
// What curvilinear triangles and PN triangles share: each triangle of a mesh replaced
// by (2^level)² triangles on a patch over it. Only the patch differs, so it is a
// function of the triangle's corners and the barycentric point (u at the first corner,
// v the second, w the third); the triangle layout, the limits and the normals' fallback
// are here once.

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "render/mesh/mesh_file.hpp"
#include "render/mesh/triangle_mesh.hpp"

namespace aquapool::render::mesh {

inline constexpr std::uint32_t kMaxPatchLevel = 5;

// Throws MeshError, prefixed with `what`, for a level above kMaxPatchLevel or a result
// above kMaxMeshTriangles.
inline void check_patch_level(const TriangleMesh& mesh, std::uint32_t level, const std::string& what) {
  if (level > kMaxPatchLevel) {
    throw MeshError(what + " level must be in 0.." + std::to_string(kMaxPatchLevel) + ", got " + std::to_string(level));
  }
  const std::size_t n = std::size_t{1} << level;
  if (mesh.triangle_count() * n * n > kMaxMeshTriangles) {
    throw MeshError(what + " level " + std::to_string(level) + " would make " +
                    std::to_string(mesh.triangle_count() * n * n) + " triangles, more than " +
                    std::to_string(kMaxMeshTriangles));
  }
}

// `patch(t, u, v, w)` gives triangle t's point and (not necessarily unit) normal at
// (u, v, w) as a std::pair<Eigen::Vector3d, Eigen::Vector3d>. The output shares no
// vertices between triangles: it is closed where the patches agree along shared edges.
template <class Patch>
TriangleMesh tessellate_patches(const TriangleMesh& mesh, std::uint32_t level, Patch&& patch) {
  const std::uint32_t n = 1u << level;
  TriangleMesh out;
  const std::size_t per_triangle = static_cast<std::size_t>(n + 1) * (n + 2) / 2;
  out.positions.reserve(mesh.triangle_count() * per_triangle);
  out.normals.reserve(mesh.triangle_count() * per_triangle);
  out.indices.reserve(mesh.triangle_count() * n * n * 3);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    // Row r holds r + 1 points from the first corner towards the opposite edge.
    for (std::uint32_t r = 0; r <= n; ++r) {
      for (std::uint32_t k = 0; k <= r; ++k) {
        const double v = static_cast<double>(r - k) / n, w = static_cast<double>(k) / n, u = 1 - v - w;
        const auto [p, normal] = patch(t, u, v, w);
        const double length = normal.norm();
        const bool usable = std::isfinite(length) && length > 1e-12;
        out.positions.push_back(p.template cast<float>());
        out.normals.push_back(usable ? Eigen::Vector3f((normal / length).template cast<float>())
                                     : Eigen::Vector3f(Eigen::Vector3f::UnitY()));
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
