#pragma once
// `aquapool-bench faults`: every standard network fault (bench/faults/fault_run.hpp) run
// `repeats` times through the fault relay against a fresh aquapoold; reports each
// scenario's recovery times (fault end → every subscriber holds the server's
// version of that moment), lost acknowledged writes and convergence.

#include <cstdint>
#include <filesystem>
#include <string>

#include "bench/harness/command.hpp"

namespace aquapool::bench::faults {

struct FaultBenchOptions {
  std::uint32_t repeats = 5;
  std::uint32_t subscribers = 3;
  double write_hz = 100;
  // Server in network namespace aqp-faults-s (10.204.0.1, a veth away), so the
  // relay's leg to it crosses namespaces; needs root.
  bool netns = false;
  std::filesystem::path out_dir = "out/faults";
};

// Prints the table, writes faults.csv, faults-runs.csv and faults-recovery.png;
// returns 0, or 1 when an acknowledged write was lost or a run did not converge.
int run_fault_bench(const FaultBenchOptions& options);

// `aquapool-bench faults`: adds the subcommand and its options to `app`.
harness::Command add_faults_command(CLI::App& app);

}  // namespace aquapool::bench::faults
