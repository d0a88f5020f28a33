#pragma once
// Starts a whole cluster from a cluster config (deploy/aqua-room.json): aquapoold with
// the config's pools and roles, the display geometry written to the pipe and
// projector pools, the animator, the head tracker when the config has a "tracking"
// section (bench/harness/room.hpp), and one render node per display, each writing its frames. This is what an operator runs to bring a room up on one host.
// With a console port, aquapool-console serves the room's displays live beside it
// (docs/CONSOLE.md), reading the nodes' frame taps aquapool-<run id>-<display>, and the
// room runs until Ctrl-C unless --seconds says otherwise.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "bench/harness/command.hpp"
#include "client/transport_cli.hpp"

namespace aquapool::bench::coherence {

struct ClusterOptions {
  std::filesystem::path config;
  std::filesystem::path out_dir = "out/cluster";
  double seconds = 4;      // how long the nodes run; 0: until Ctrl-C
  double update_hz = 30;   // the animator's rate
  double fps = 30;
  client::TransportFlags transport;  // dds: no aquapoold; the bench holds the pipe and projector pools
  std::optional<std::uint16_t> console_port;  // run aquapool-console on it (0: any free port)
  std::string run_id;                         // with a console: names the frame taps; empty: cluster-<pid>
};

// Returns 0 when every node ran and wrote frames; the last frame of each display is
// copied to out_dir/<display>.png.
int run_cluster(const ClusterOptions& options);

// `aquapool-bench cluster`: adds the subcommand and its options to `app`.
harness::Command add_cluster_command(CLI::App& app);

}  // namespace aquapool::bench::coherence
