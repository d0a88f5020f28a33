#pragma once
// aquapool-bench tracking: what head tracking costs and how well it does.
//  1. Motion-to-photon on the AQUA config, per sync mode: the room with its tracker
//     walking the users' heads, one node per display with a frame tap; for each head
//     sample, the time from its stamp to the present time of the first frame that
//     used it. And the coherence of each user's displays while the head moves: at
//     20 Hz grab instants, do all of a user's displays show the same eye?
//  2. Prediction (none / constant velocity / constant acceleration) as an accuracy
//     knob: the eye-position error against the synthetic walk's true path at each
//     horizon (a sweep and the latencies part 1 measured), and the time one
//     prediction takes.

#include <filesystem>
#include <string>
#include <vector>

#include "bench/harness/command.hpp"
#include "client/transport_cli.hpp"
#include "pools/elements.hpp"

namespace aquapool::bench::latency {

struct TrackingBenchOptions {
  std::filesystem::path config;
  std::vector<std::string> modes{"free", "locked", "barrier"};
  std::vector<std::string> predictions{"none", "velocity", "acceleration"};
  std::string node_prediction = "none";  // what the nodes of part 1 run with
  double seconds = 4;                    // per mode
  double fps = 30;
  int latency_budget_ms = 50;
  std::vector<double> horizons_ms{0, 10, 20, 35, 50, 75, 100, 150};
  double noise_mm = 0.5;                 // the walk's sensor noise in part 2
  double walk_seconds = 120;             // walk time scored per horizon in part 2
  std::filesystem::path out_dir = "out/tracking";
  client::TransportFlags transport;      // tcp: the room's own aquapoold; dds: no server
};

int run_tracking_bench(const TrackingBenchOptions& options);

// The eye offset and separation of the projector bound to sensor 0 in `config`: the eyes
// the prediction rows score. Throws std::runtime_error when no projector is bound.
pools::ProjectorElement first_bound_projector(const std::filesystem::path& config);

// `aquapool-bench tracking`: adds the subcommand and its options to `app`.
harness::Command add_tracking_command(CLI::App& app);

}  // namespace aquapool::bench::latency
