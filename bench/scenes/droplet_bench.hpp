#pragma once
// aquapool-bench droplet: what the droplet scene's accuracy knobs cost in time. For
// integration sub-steps, the footprint-averaged normal and the bump-map resolution:
// the time of one simulation step for 100, 1,000 and 10,000 droplets, the deviation of
// the droplets' paths from a fine-step reference, and how far they meander; then the
// frame rate of the scene at 800×600.

#include <cstdint>
#include <filesystem>
#include <string>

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

// `aquapool-bench droplet`: adds the subcommand and its options to `app`.
harness::Command add_droplet_command(CLI::App& app);

}  // namespace aquapool::bench::scenes
