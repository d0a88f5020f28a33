#pragma once
// `aquapool-bench badclients`: a well-behaved writer and subscriber measure
// commit-to-callback latency on a live aquapoold, first alone (the baseline), then
// while each kind of bad client (bench/faults/bad_clients.hpp) hammers the same server, and
// with all of them at once. The claim under test: the good client's p99 stays within
// 2× of its baseline, and every bad connection is closed (or refused) promptly.

#include <filesystem>
#include <string>

#include "bench/harness/command.hpp"

namespace aquapool::bench::faults {

struct BadClientBenchOptions {
  double seconds = 20;  // per condition: 2,000 samples at 100 Hz, so p99 is the 20th largest, not the 5th
  double rate_hz = 100;
  std::filesystem::path out_dir = "out/badclients";
};

// Prints the table and writes badclients.csv; returns 0.
int run_bad_client_bench(const BadClientBenchOptions& options);

// `aquapool-bench badclients`: adds the subcommand and its options to `app`.
harness::Command add_badclients_command(CLI::App& app);

}  // namespace aquapool::bench::faults
