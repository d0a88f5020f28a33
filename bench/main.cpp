// aquapool-bench: the measurements behind aquapool's claims. Each subcommand starts
// what it needs (aquapoold, writers, nodes) on loopback, runs for a bounded time,
// prints a table and writes CSV (and plots) under --out. Each bench adds its own
// subcommand with its options (harness/command.hpp); this is the list of them.

#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/accuracy/accuracy_bench.hpp"
#include "bench/coherence/cluster_run.hpp"
#include "bench/coherence/coherence_bench.hpp"
#include "bench/compare/compare_bench.hpp"
#include "bench/console/console_cost_bench.hpp"
#include "bench/dds/dds_depth_bench.hpp"
#include "bench/dds/ddssync_bench.hpp"
#include "bench/dds/multihost_run.hpp"
#include "bench/faults/bad_client_bench.hpp"
#include "bench/faults/fault_bench.hpp"
#include "bench/faults/journal_bench.hpp"
#include "bench/faults/rejoin_bench.hpp"
#include "bench/faults/snow_rejoin_bench.hpp"
#include "bench/faults/soak_bench.hpp"
#include "bench/harness/child_process.hpp"
#include "bench/harness/command.hpp"
#include "bench/latency/clock_bench.hpp"
#include "bench/latency/fanout_bench.hpp"
#include "bench/latency/tracking_bench.hpp"
#include "bench/scenes/droplet_bench.hpp"
#include "bench/scenes/ibl_bench.hpp"
#include "bench/scenes/present_cost_bench.hpp"
#include "bench/room/room_bench.hpp"
#include "bench/scenes/snow_bench.hpp"

int main(int argc, char** argv) {
  using namespace aquapool::bench;
  harness::reap_children_on_signal();
  CLI::App app{"aquapool-bench: fan-out latency and frame-coherence benchmarks"};
  app.require_subcommand(1);
  // In the order --help lists them (a braced list is evaluated left to right).
  const std::vector<harness::Command> commands{
      latency::add_fanout_command(app),
      coherence::add_coherence_command(app),
      coherence::add_cluster_command(app),
      dds::add_multihost_command(app),
      room::add_room_command(app),
      latency::add_clock_command(app),
      latency::add_tracking_command(app),
      faults::add_journal_command(app),
      scenes::add_droplet_command(app),
      scenes::add_snow_command(app),
      scenes::add_irradiance_command(app),
      scenes::add_ibl_command(app),
      scenes::add_present_cost_command(app),
      accuracy::add_accuracy_command(app),
      faults::add_faults_command(app),
      faults::add_soak_command(app),
      faults::add_badclients_command(app),
      faults::add_rejoin_command(app),
      faults::add_snow_rejoin_command(app),
      compare::add_compare_command(app),
      dds::add_ddssync_command(app),
      dds::add_ddsdepth_command(app),
      console::add_console_cost_command(app),
  };
  CLI11_PARSE(app, argc, argv);
  try {
    for (const auto& command : commands) {
      if (*command.app) return command.run();
    }
  } catch (const std::exception& e) {
    std::cerr << "aquapool-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
