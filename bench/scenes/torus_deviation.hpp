#pragma once
// How far a triangle mesh of the analytic torus is from the torus: the largest and the
// RMS distance over the corners, edge midpoints and centroid of every triangle, in
// units of the minor radius. The measure of curvilinear subdivision in aquapool-bench
// ibl and accuracy.

#include "render/mesh/torus.hpp"
#include "render/mesh/triangle_mesh.hpp"

namespace aquapool::bench::scenes {

struct TorusDeviation {
  double max = 0, rms = 0;  // fractions of the minor radius
};

TorusDeviation torus_deviation(const render::mesh::TorusShape& shape, const render::mesh::TriangleMesh& mesh);

}  // namespace aquapool::bench::scenes
