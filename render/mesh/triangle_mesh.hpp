#pragma once
// An indexed triangle mesh with one unit normal per vertex: what the lit object draws
// and what curvilinear smoothing refines.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "render/error.hpp"

namespace aquapool::render::mesh {

// A mesh file is missing, malformed, empty, or a generator got impossible parameters;
// the message names the file or the parameter.
class MeshError : public RenderError {
 public:
  using RenderError::RenderError;
};

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // unit, one per position
  std::vector<std::uint32_t> indices;    // three per triangle

  std::size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace aquapool::render::mesh
