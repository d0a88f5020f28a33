#include "render/snow/snow_mesh.hpp"

#include <algorithm>

namespace aquapool::render::snow {

namespace {

void push3(std::vector<float>& v, float a, float b, float c) { v.insert(v.end(), {a, b, c}); }

Eigen::Vector3f outward(Side side) {
  switch (side) {
    case Side::MinX: return {-1, 0, 0};
    case Side::MaxX: return {1, 0, 0};
    case Side::MinZ: return {0, 0, -1};
    case Side::MaxZ: return {0, 0, 1};
  }
  return {0, 1, 0};
}

}  // namespace

float snow_alpha(float depth, float opaque_depth) {
  if (!(depth > 0) || !(opaque_depth > 0)) return 0.0f;
  return std::min(1.0f, depth / opaque_depth);
}

void build_snow_mesh(const SnowCover& cover, NormalMethod method, Pattern pattern,
                     const std::vector<std::uint32_t>& top_indices, SnowMesh& mesh) {
  mesh.positions.clear();
  mesh.normals.clear();
  mesh.colors.clear();
  mesh.indices.assign(top_indices.begin(), top_indices.end());
  const HeightGrid grid = cover.surface();
  const std::vector<Eigen::Vector3f> normals = vertex_normals(grid, method, pattern);
  const float opaque = cover.spec().opaque_depth;
  auto add_vertex = [&](std::size_t point, double y, const Eigen::Vector3f& n) {
    const std::uint32_t column = static_cast<std::uint32_t>(point % cover.columns());
    const std::uint32_t row = static_cast<std::uint32_t>(point / cover.columns());
    push3(mesh.positions, static_cast<float>(cover.x_of(column)), static_cast<float>(y),
          static_cast<float>(cover.z_of(row)));
    push3(mesh.normals, n[0], n[1], n[2]);
    mesh.colors.insert(mesh.colors.end(),
                       {kSnowColor[0], kSnowColor[1], kSnowColor[2], snow_alpha(cover.depth(point), opaque)});
  };
  for (std::size_t i = 0; i < grid.size(); ++i) add_vertex(i, grid.heights[i], normals[i]);

  for (Side side : {Side::MinX, Side::MaxX, Side::MinZ, Side::MaxZ}) {
    const std::vector<std::size_t> points = side_points(cover, side);
    const auto first = static_cast<std::uint32_t>(mesh.vertex_count());
    for (std::size_t p : points) {
      add_vertex(p, grid.heights[p], normals[p]);
      add_vertex(p, cover.ground(p), outward(side));
    }
    for (std::uint32_t k = 0; k + 1 < points.size(); ++k) {
      const std::uint32_t top0 = first + 2 * k, bottom0 = top0 + 1, top1 = top0 + 2, bottom1 = top0 + 3;
      mesh.indices.insert(mesh.indices.end(), {top0, bottom0, top1, top1, bottom0, bottom1});
    }
  }
}

}  // namespace aquapool::render::snow
