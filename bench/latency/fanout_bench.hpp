#pragma once
// Fan-out latency: one writer commits at a fixed rate, S subscribers record the time
// from the commit stamp to their update callback. Writer, server and subscribers
// share this host's CLOCK_MONOTONIC, so the difference needs no clock model. Over
// DDS there is no server: the writer stamps the commit and the CPU column is "-".

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/harness/command.hpp"
#include "client/transport_cli.hpp"

namespace aquapool::bench::latency {

struct FanoutOptions {
  std::vector<std::uint32_t> subscribers{1, 10, 30};
  std::vector<std::uint32_t> floats{100, 10000, 100000};  // in the pool
  std::uint32_t elements = 1;  // the pool's floats split into; a commit writes one
  double rate_hz = 60;
  double seconds = 4;       // per configuration, after warm-up
  std::uint32_t warmup_commits = 20;
  std::filesystem::path out_dir = "out/bench";
  client::TransportFlags transport;
};

// Runs every configuration, prints the table and writes fanout.csv; returns 0.
int run_fanout_bench(const FanoutOptions& options);

// `aquapool-bench fanout`: adds the subcommand and its options to `app`.
harness::Command add_fanout_command(CLI::App& app);

}  // namespace aquapool::bench::latency
