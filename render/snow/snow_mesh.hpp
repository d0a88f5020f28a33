#pragma once
// The triangles of one cover, ready for glDrawElements: the snow's top surface with its
// vertex normals and, around it, the side walls of §3.4 (from the top's edge down to
// the ground; the normal is the surface's at the top, perpendicular to the wall at the
// ground, so Gouraud shading rounds the edge). Colours are slightly blue snow (§5),
// with alpha rising from 0 at no depth to 1 at the material's opaque depth (§3.3).

#include <array>
#include <cstdint>
#include <vector>

#include "render/snow/cover.hpp"
#include "render/snow/normals.hpp"
#include "render/snow/triangulation.hpp"

namespace aquapool::render::snow {

inline constexpr std::array<float, 3> kSnowColor{0.90f, 0.94f, 1.0f};

struct SnowMesh {
  std::vector<float> positions;  // x, y, z per vertex
  std::vector<float> normals;    // x, y, z per vertex
  std::vector<float> colors;     // r, g, b, a per vertex
  std::vector<std::uint32_t> indices;  // triangles
  std::size_t vertex_count() const { return positions.size() / 3; }
};

// Alpha of snow `depth` m deep on a material opaque at `opaque_depth`.
float snow_alpha(float depth, float opaque_depth);

// Rebuilds `mesh` (reusing its storage) from the cover's current snow.
// `top_indices` is triangulate(cover.columns(), cover.rows(), pattern), computed once.
void build_snow_mesh(const SnowCover& cover, NormalMethod method, Pattern pattern,
                     const std::vector<std::uint32_t>& top_indices, SnowMesh& mesh);

}  // namespace aquapool::render::snow
