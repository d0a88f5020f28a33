#pragma once
// What the DDS transport's serverless swap barrier and clock cost (docs/DDS.md,
// "Barrier and clock without a server"): the round time of a barrier of N member
// processes arriving back to back, and a clock exchange's round trip and offset
// error against the elected reference; and the barrier timeout's trade-off — the stall
// when a member is killed against rounds released without a member that was only
// slow. Every member is its own process (forked
// before any DDS entity exists here) with its own participant, on loopback. One
// kernel clock serves all, so the true offset is 0 and the measured one is the error.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "bench/harness/command.hpp"

namespace aquapool::bench::dds {

struct DdsSyncOptions {
  std::vector<std::uint32_t> members = {2, 4, 8};
  std::uint32_t frames = 300;  // measured barrier rounds per member count, after 20 of warm-up
  std::uint32_t pings = 500;   // clock exchanges, back to back
  std::vector<std::uint32_t> timeouts_ms = {1, 2, 5, 10, 50, 250};  // the barrier-timeout sweep
  std::filesystem::path out_dir = "out/ddssync";
};

int run_ddssync_bench(const DdsSyncOptions& options);

// `aquapool-bench ddssync`: adds the subcommand and its options to `app`.
harness::Command add_ddssync_command(CLI::App& app);

}  // namespace aquapool::bench::dds
