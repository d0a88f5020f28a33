#pragma once
// The lat-long convention every part of the lighting uses (docs/LIGHTING.md), so that a
// normal looks up the same texel on the CPU (per-vertex) and in GLSL (per-pixel):
//   θ ∈ [0, π] from +y (up), φ ∈ [−π, π) with φ = atan2(x, −z);
//   direction = (sin θ sin φ, cos θ, −sin θ cos φ);
//   texel (i, j) of a W × H map has its centre at u = (i + ½)/W = (φ + π)/2π,
//   v = (j + ½)/H = θ/π. The image centre looks along −z, the scene's view direction.

#include <cstdint>

#include <Eigen/Core>

#include "render/ibl/panorama.hpp"

namespace aquapool::render::ibl {

// Unit direction through the centre of texel (x, y) of a width × height map.
Eigen::Vector3d texel_direction(std::uint32_t x, std::uint32_t y, std::uint32_t width, std::uint32_t height);

// Exact solid angle of one texel in row y: (2π / W)(cos θ_top − cos θ_bottom). A row
// sums to its band of the sphere and the whole map to 4π.
double texel_solid_angle(std::uint32_t y, std::uint32_t width, std::uint32_t height);

// (u, v) in [0, 1] of a direction (need not be unit; the zero vector maps to the zenith).
Eigen::Vector2d direction_to_uv(const Eigen::Vector3d& direction);

// Bilinear lookup at a direction, wrapping across the φ = ±π seam as GL_LINEAR with
// GL_REPEAT in u does. Within half a texel of a pole, where a lat-long map's rows no
// longer surround the direction, it blends towards the pole value (the mean of the
// first or last row), so the lookup is continuous at the poles from every φ. The GLSL
// lookup_latlong (tone_map.hpp) does the same with the texture.
Eigen::Vector3d sample_bilinear(const Panorama& map, const Eigen::Vector3d& direction);

// Mean of row y: the value at the pole for row 0 and row height − 1.
Eigen::Vector3d row_mean(const Panorama& map, std::uint32_t y);

}  // namespace aquapool::render::ibl
