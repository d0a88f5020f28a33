#pragma once
// The other scenes' accuracy knobs, each through the bench core that measures it for
// its own command (bench/scenes/): snow normal method × cell size and triangulation
// pattern against surfaces with exact normals; droplet sub-steps, footprint and
// bump-map resolution against the paper's model at 64 sub-steps; curvilinear
// subdivision level against the analytic torus.

#include <string>
#include <vector>

#include "bench/accuracy/accuracy_row.hpp"
#include "bench/scenes/droplet_bench.hpp"

namespace aquapool::bench::accuracy {

std::vector<AccuracyRow> snow_rows(const std::vector<double>& cells);

// options.scene is the droplet scene (scenes/droplet.json, or a variant of it); the rest
// sizes the sweep. The rows are named `scene`; `with_default` marks the paper's model
// as the default (the shipped scene) or not (a variant).
std::vector<AccuracyRow> droplet_rows(const scenes::DropletBenchOptions& options, const std::string& scene,
                                      bool with_default);

std::vector<AccuracyRow> curvilinear_rows(std::uint32_t max_level);

}  // namespace aquapool::bench::accuracy
