#pragma once
// The torus of the curvilinear-triangle paper's figures 4 and 5, about the y axis:
// points at distance `minor_radius` from the circle of radius `major_radius` in the
// x-z plane, with exact normals, so smoothing can be measured against the true surface.

#include <cstdint>

#include "render/mesh/triangle_mesh.hpp"

namespace aquapool::render::mesh {

struct TorusShape {
  double major_radius = 0.7, minor_radius = 0.3;
  std::uint32_t major_segments = 24, minor_segments = 12;
};

// Throws MeshError unless 0 < minor < major and both segment counts are in 3..4096.
TriangleMesh make_torus(const TorusShape& shape);

// Unsigned distance from p to the torus surface.
double torus_distance(const TorusShape& shape, const Eigen::Vector3d& p);

}  // namespace aquapool::render::mesh
