#pragma once
// What the DDS transport's one knob costs and buys (docs/DDS.md, "History depth"):
// `dds_history_depth`, the samples a pool's writer keeps per instance for late
// joiners; a subscriber's reader keeps 64× that. An unpaced writer process commits as
// fast as it can to a pool of which a subscriber process holds a replica and spends
// `subscriber_work_us` on every update (a node that cannot keep up). The subscriber
// takes what arrived meanwhile as one coalesced update; only if more than its reader
// holds arrive between two takes does it lose one and read the pool afresh (a
// re-read). Per depth: the writer's commit rate, the subscriber's re-reads, the
// commits it never held and its lag, and whether it ever saw half a commit or a
// version go back (it must not).

#include <cstdint>
#include <filesystem>
#include <vector>

#include "bench/harness/command.hpp"

namespace aquapool::bench::dds {

struct DdsDepthOptions {
  std::vector<std::uint32_t> depths = {1, 2, 4, 8, 16};
  std::uint32_t commits = 2000;   // per run, unpaced
  std::uint32_t elements = 200;   // of 4 floats each; every commit writes them all
  std::uint32_t subscriber_work_us = 50000;  // per update, on the subscriber's event thread: a 50 ms stall
  std::uint32_t repeats = 3;      // runs per depth
  std::filesystem::path out_dir = "out/ddsdepth";
};

int run_dds_depth_bench(const DdsDepthOptions& options);

// `aquapool-bench ddsdepth`: adds the subcommand and its options to `app`.
harness::Command add_ddsdepth_command(CLI::App& app);

}  // namespace aquapool::bench::dds
