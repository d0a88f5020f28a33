#include "bench/scenes/torus_deviation.hpp"

#include <algorithm>
#include <cmath>

namespace aquapool::bench::scenes {

TorusDeviation torus_deviation(const render::mesh::TorusShape& shape, const render::mesh::TriangleMesh& mesh) {
  double worst = 0, sum = 0;
  std::size_t count = 0;
  const auto visit = [&](const Eigen::Vector3d& p) {
    const double d = render::mesh::torus_distance(shape, p) / shape.minor_radius;
    worst = std::max(worst, d);
    sum += d * d;
    ++count;
  };
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    Eigen::Vector3d corner[3];
    for (int k = 0; k < 3; ++k) corner[k] = mesh.positions[mesh.indices[3 * t + static_cast<std::size_t>(k)]].cast<double>();
    for (int k = 0; k < 3; ++k) {
      visit(corner[k]);
      visit((corner[k] + corner[(k + 1) % 3]) / 2);
    }
    visit((corner[0] + corner[1] + corner[2]) / 3);
  }
  return {worst, std::sqrt(sum / static_cast<double>(count))};
}

}  // namespace aquapool::bench::scenes
