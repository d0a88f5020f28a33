#pragma once
// The AQUA paper's Tests A, B and C in every sync mode, side by side with the paper's
// figures, and a scale test S (30 nodes with small viewports, 10,000 shared floats per
// commit at 30 Hz): each cell run --repeats times, a table of medians and spreads on
// the terminal, coherence.csv, and PNG plots under --out.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/harness/command.hpp"
#include "client/transport_cli.hpp"

namespace aquapool::bench::coherence {

struct CoherenceOptions {
  std::vector<std::string> tests{"A", "B", "C"};
  std::vector<std::string> modes{"free", "locked", "barrier"};
  std::vector<double> rates{10, 20, 30, 40, 50};
  std::vector<std::uint32_t> objects{1, 20, 50, 100, 150, 180, 200};
  std::uint32_t nodes = 2;
  std::uint32_t grabs = 200;
  std::uint32_t width = 800, height = 600;  // the paper's; Test S uses 160x120
  double fps = 60;
  int latency_budget_ms = 50;
  // Barrier: a swap release is presented this long after it, time for it to reach
  // every member; default 5 ms, and 25 ms for Test S's 30 nodes on a small host.
  std::optional<int> barrier_present_lead_ms;
  std::uint32_t repeats = 3;        // runs of each cell: the table gives the median and the spread
  std::optional<std::uint64_t> seed;  // of the grab instants; default: a random one, printed
  std::uint32_t extra_draw_ms = 0;  // the last node draws this much slower
  std::string clock = "auto";       // the nodes' --clock: estimate, as nodes on several hosts
  std::string present = "offscreen";  // window: the nodes in X11 windows side by side
  std::string grab = "tap";           // screen: also read the X screen at each instant
  std::filesystem::path scene;      // default: scenes/fan.json of the source tree
  std::filesystem::path out_dir = "out/coherence";
  client::TransportFlags transport;  // dds: Tests B and S only (A and C place a server remotely)
};

// The --quick run, the README's main job: Test B at 30 Hz only, every mode, one run.
CoherenceOptions quick_coherence_options(CoherenceOptions options);

int run_coherence_bench(const CoherenceOptions& options);


// `aquapool-bench coherence`: adds the subcommand and its options to `app`.
harness::Command add_coherence_command(CLI::App& app);

}  // namespace aquapool::bench::coherence
