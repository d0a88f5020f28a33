#pragma once
// `aquapool-bench present-cost`: what showing a frame in a window costs a node, per
// scene. Each scene's 800×600 frame (stepped, drawn and read back for the frame tap,
// as a node does) is timed off screen (OSMesa) and in a window (the same, plus the
// swap and the wait for the X server to take it), in alternating rounds so that a
// change of load falls on both. Needs an X server ($DISPLAY; xvfb-run gives one).

#include <filesystem>
#include <vector>

#include "bench/harness/command.hpp"

namespace aquapool::bench::scenes {

struct PresentCostOptions {
  std::vector<std::filesystem::path> scenes;  // empty: fan, snow, droplet, lit object
  std::uint32_t frames = 240;                 // per scene and presentation, over all rounds
  std::uint32_t rounds = 4;
  std::filesystem::path out_dir = "out/present-cost";
};

int run_present_cost_bench(const PresentCostOptions& options);

// `aquapool-bench present-cost`: adds the subcommand and its options to `app`.
harness::Command add_present_cost_command(CLI::App& app);

}  // namespace aquapool::bench::scenes
