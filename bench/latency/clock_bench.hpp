#pragma once
// How well a node knows the server's clock. aquapoold and its clients here share one
// kernel's CLOCK_MONOTONIC (also across network namespaces), so the true offset is
// zero and the estimate's distance from zero is its error.

#include <filesystem>

#include "bench/harness/command.hpp"

namespace aquapool::bench::latency {

struct ClockBenchOptions {
  double seconds = 10;
  std::filesystem::path out_dir = "out/bench";
};

int run_clock_bench(const ClockBenchOptions& options);

// `aquapool-bench clock`: adds the subcommand and its options to `app`.
harness::Command add_clock_command(CLI::App& app);

}  // namespace aquapool::bench::latency
