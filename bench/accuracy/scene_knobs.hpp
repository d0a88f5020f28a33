#pragma once
// The other scenes' accuracy knobs, each through the bench core that measures it for
// its own command (bench/scenes/): snow normal method × cell size and triangulation
// pattern against surfaces with exact normals; flake count against the closed-form
// depth; droplet sub-steps, footprint and bump-map resolution against the paper's
// model at 64 sub-steps; curvilinear subdivision level, edge curve and PN triangles
// against the analytic torus.

#include <string>
#include <vector>

#include "bench/accuracy/accuracy_row.hpp"
#include "bench/scenes/droplet_bench.hpp"

namespace aquapool::bench::accuracy {

std::vector<AccuracyRow> snow_rows(const std::vector<double>& cells);

// The triangulation patterns against their straight-line artefact (render/snow/
// triangulation.hpp), as their own scene: another unit.
std::vector<AccuracyRow> triangulation_rows();

// Flake count against the graininess of the snow it lays (bench/scenes/snow_flake_noise.hpp)
// after `ticks` ticks, as its own scene: its error is another unit.
std::vector<AccuracyRow> flake_rows(const std::vector<std::uint32_t>& counts, std::uint64_t ticks);

// options.scene is the droplet scene (scenes/droplet.json, or a variant of it); the rest
// sizes the sweep. The rows are named `scene`; `with_default` marks the paper's model
// as the default (the shipped scene) or not (a variant).
std::vector<AccuracyRow> droplet_rows(const scenes::DropletBenchOptions& options, const std::string& scene,
                                      bool with_default);

std::vector<AccuracyRow> curvilinear_rows(std::uint32_t max_level);

}  // namespace aquapool::bench::accuracy
