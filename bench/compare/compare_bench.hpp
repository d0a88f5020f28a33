#pragma once
// `aquapool-bench compare` (docs/COMPARE.md): aquapool over TCP and over DDS side by
// side with Redis pub/sub and ZeroMQ PUB/SUB, on this host, in one run. Every system
// carries the same payload (bench/compare/payload.hpp) at the same pacing from a writer in
// the bench process to subscriber processes (aquapool-compare-peer):
//   fan-out:   latency p50/p99/max, delivered updates/s and MB/s, messages lost;
//   coherence: Test B at state level, no rendering — display processes with a 60 Hz
//              frame loop, free or locked, sampled at 20 Hz for disagreement; and for
//              aquapool over TCP and DDS also with real render nodes (bench/compare/render.hpp).
// The bench starts and stops every server and peer itself; each step is bounded in
// time, and children are reaped however the run ends.

#include <cstdint>
#include <filesystem>

#include <string>
#include <vector>

#include "bench/harness/command.hpp"

namespace aquapool::bench::compare {

struct CompareOptions {
  std::vector<std::string> systems{"aquapool-tcp", "aquapool-dds", "redis", "zeromq"};
  // Fan-out.
  std::vector<std::uint32_t> subscribers{1, 10, 30};
  std::vector<std::uint32_t> floats{100, 10000};
  double rate_hz = 60;
  double seconds = 4;  // measured, per row
  std::uint32_t warmup_messages = 20;
  // Coherence, Test B.
  std::vector<std::string> modes{"free", "locked"};
  std::uint32_t displays = 3;
  double coherence_rate_hz = 30;
  std::uint32_t samples = 200;  // at 20 Hz
  double display_fps = 60;
  double latency_budget_ms = 50;  // locked mode's D
  std::uint32_t coherence_floats = 100;
  std::uint32_t render_nodes = 2;    // Test B with aquapool-node, as in the paper
  bool skip_fanout = false, skip_coherence = false, skip_render = false;
  std::string dds_config;  // aquapool-dds rows: another Cyclone DDS XML (empty: deploy/cyclonedds-loopback.xml)
  std::filesystem::path out_dir = "out/compare";
};

// The --quick smoke run: the same rows at tiny counts.
CompareOptions quick_compare_options(CompareOptions options);

// Runs every row, prints the tables, writes compare_fanout.csv, compare_coherence.csv
// and one p99 plot per payload size to out_dir; returns 0, or 1 when a row failed
// (the tables say which and why).
int run_compare_bench(const CompareOptions& options);

// `aquapool-bench compare`: adds the subcommand and its options to `app`.
harness::Command add_compare_command(CLI::App& app);

}  // namespace aquapool::bench::compare
