#pragma once
// aquapool-bench droplet: what the droplet scene's accuracy knobs cost in time. For
// integration sub-steps, the footprint-averaged normal and the bump-map resolution:
// the time of one simulation step for 100, 1,000 and 10,000 droplets, the deviation of
// the droplets' paths from a fine-step reference, and how far they meander; then the
// frame rate of the scene at 800×600.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/harness/command.hpp"

namespace aquapool::bench::scenes {

struct DropletBenchOptions {
  std::string scene;                  // scenes/droplet.json
  std::filesystem::path out_dir = "out/droplet";
  std::uint32_t path_ticks = 300;     // length of the compared paths
  std::uint32_t paths = 200;          // droplets per path comparison
  std::uint32_t timing_ticks = 10;    // ticks per timed run
  std::uint32_t repeats = 15;         // timed runs per cell; the median is reported
  std::uint32_t frames = 120;         // frames per frame-rate row
  std::uint32_t width = 800, height = 600;
};

int run_droplet_bench(const DropletBenchOptions& options);

// One setting of the accuracy knobs (the paper's model, sub-steps, footprint, bump-map
// resolution): the median time of one simulation step for 100, 1,000 and 10,000
// droplets, and how far the droplets' paths stray from the paper's model at 64
// sub-steps (per droplet the largest distance; median and 90th percentile).
struct DropletKnobResult {
  std::string knob, value;
  std::uint32_t sub_steps = 1, footprint = 1, resolution = 0;
  double us_per_step[3] = {0, 0, 0};
  double deviation_p50_mm = 0, deviation_p90_mm = 0, meander_mm = 0;
};
struct DropletKnobSweep {
  std::uint32_t full_resolution = 0;  // the scene's bump map
  double reference_meander_mm = 0;
  std::vector<DropletKnobResult> rows;  // the paper's model first
};
// Builds the scene of options.scene and sweeps every knob. Throws for a scene without a
// bump_surface and a droplet_flow.
DropletKnobSweep measure_droplet_knobs(const DropletBenchOptions& options);

// `aquapool-bench droplet`: adds the subcommand and its options to `app`.
harness::Command add_droplet_command(CLI::App& app);

}  // namespace aquapool::bench::scenes
