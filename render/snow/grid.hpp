#pragma once
// A regular grid of surface heights over the x-z plane (world +y is up): the shape the
// triangulation patterns and the normal methods work on, without any snow semantics, so
// that a known surface (a ridge roof, a sine bump) can be measured against its analytic
// normals.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aquapool::render::snow {

struct HeightGrid {
  std::uint32_t columns = 0;  // points along x
  std::uint32_t rows = 0;     // points along z
  double step_x = 1, step_z = 1;
  double origin_x = 0, origin_z = 0;
  std::vector<double> heights;  // row-major: index = row * columns + column

  std::size_t index(std::uint32_t column, std::uint32_t row) const {
    return static_cast<std::size_t>(row) * columns + column;
  }
  Eigen::Vector3d point(std::uint32_t column, std::uint32_t row) const {
    return {origin_x + step_x * column, heights[index(column, row)], origin_z + step_z * row};
  }
  std::size_t size() const { return heights.size(); }
};

}  // namespace aquapool::render::snow
