#pragma once
// `aquapool-bench rejoin`: two render nodes in barrier mode with the animator; one
// node is lost mid-run and comes back, in two ways — killed (SIGKILL) and started
// again, or hung (SIGSTOP) and resumed — while the bench records every frame both
// nodes present (their frame taps). Reported: how many frame slots the surviving
// node missed when the other went and when it came back, how long the returning
// node took to present its first frame, and how many frames until it showed the
// same frame number with the same version as the survivor (in step again).

#include <cstdint>
#include <filesystem>
#include <string>

#include "bench/harness/command.hpp"

namespace aquapool::bench::faults {

struct RejoinOptions {
  std::uint32_t repeats = 3;
  double fps = 30;
  double update_hz = 30;
  std::uint32_t barrier_timeout_ms = 250;
  double away_seconds = 1.5;  // between the loss and the return
  std::filesystem::path scene;
  std::filesystem::path out_dir = "out/rejoin";
};

// Prints the table, writes rejoin.csv and rejoin-frames.png (the first run's present
// intervals over time); returns 0, or 1 when a returning node never got in step.
int run_rejoin_bench(const RejoinOptions& options);

// `aquapool-bench rejoin`: adds the subcommand and its options to `app`.
harness::Command add_rejoin_command(CLI::App& app);

}  // namespace aquapool::bench::faults
