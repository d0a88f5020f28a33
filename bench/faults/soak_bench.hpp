#pragma once
// `aquapool-bench soak`: 30 subscribers × 10,000 floats at 60 Hz behind the fault
// relay running a looping fault mix, for a bounded time. Samples aquapoold's
// resident memory every second (it must stay flat: output per subscriber is
// bounded by design) and, once the faults stop, checks that every replica
// converges to the server's final state.

#include <cstdint>
#include <filesystem>
#include <string>

#include "bench/harness/command.hpp"

namespace aquapool::bench::faults {

struct SoakOptions {
  double seconds = 60;
  std::uint32_t subscribers = 30;
  std::uint32_t floats = 10000;
  double rate_hz = 60;
  std::string script;  // fault script file; empty: the built-in mix (docs/FAULTS.md)
  std::filesystem::path out_dir = "out/soak";
};

// Prints the table, writes soak.csv, soak-memory.csv and soak-memory.png; returns 0,
// or 1 when the replicas did not converge.
int run_soak_bench(const SoakOptions& options);

// `aquapool-bench soak`: adds the subcommand and its options to `app`.
harness::Command add_soak_command(CLI::App& app);

}  // namespace aquapool::bench::faults
