#include "bench/coherence/cluster_run.hpp"

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/room.hpp"
#include "client/data_files.hpp"
#include "bench/harness/table.hpp"
#include "client/transport_cli.hpp"

namespace aquapool::bench::coherence {

using harness::ChildProcess;
using harness::Room;
using harness::Table;

int run_cluster(const ClusterOptions& o) {
  Room room({.config = o.config, .out_dir = o.out_dir, .update_hz = o.update_hz, .transport = o.transport});
  std::cout << (o.transport.transport == "dds" ? "pools in " : "aquapoold on ") << room.address() << " with the pools of "
            << o.config.string() << "\n";
  if (room.head_tracked()) std::cout << "aquapool-tracker walks the users' heads (the config's 'tracking' section)\n";

  const auto& names = room.displays();
  std::vector<ChildProcess> nodes;
  for (std::size_t i = 0; i < names.size(); ++i) {
    nodes.emplace_back(room.node_spec(i, {"--fps", std::to_string(o.fps), "--seconds", std::to_string(o.seconds),
                                          "--out", (o.out_dir / "frames" / names[i]).string(), "--out-every", "15"}));
    const int sensor = room.display_sensors().at(i);
    std::cout << "node '" << names[i] << "' shows display " << i
              << (sensor >= 0 ? ", head-tracked by sensor " + std::to_string(sensor) : std::string()) << "\n";
  }

  Table table({"display", "exit", "frames_written", "last_frame"});
  int failures = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto status = nodes[i].wait(std::chrono::milliseconds(static_cast<int>(o.seconds * 1000) + 30000));
    const int code = status.value_or(nodes[i].stop());
    std::filesystem::path last;
    std::size_t written = 0;
    const auto dir = o.out_dir / "frames" / names[i];
    if (std::filesystem::exists(dir)) {
      for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++written;
        if (last.empty() || std::filesystem::last_write_time(entry) > std::filesystem::last_write_time(last)) {
          last = entry.path();
        }
      }
    }
    const auto shown = o.out_dir / (names[i] + ".png");
    if (!last.empty()) std::filesystem::copy_file(last, shown, std::filesystem::copy_options::overwrite_existing);
    if (code != 0 || last.empty()) ++failures;
    table.add_row({names[i], std::to_string(code), std::to_string(written), last.empty() ? "-" : shown.string()});
  }
  table.print(std::cout);
  if (failures > 0) std::cout << failures << " node(s) failed; their logs are in " << o.out_dir.string() << "\n";
  return failures == 0 ? 0 : 1;
}

harness::Command add_cluster_command(CLI::App& app) {
  const auto options = std::make_shared<ClusterOptions>();
  options->config = client::data_file("deploy/aqua-room.json");
  auto* command = app.add_subcommand("cluster", "start aquapoold, the animator and one node per display of a cluster config");
  command->add_option("--config", options->config, "cluster config")->check(CLI::ExistingFile)->capture_default_str();
  harness::add_seconds_option(*command, options->seconds, "how long the nodes run");
  command->add_option("--fps", options->fps, "node refresh rate")->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "frames, logs and one PNG per display");
  client::add_transport_choice(*command, options->transport);
  return {command, [options] { return run_cluster(*options); }};
}

}  // namespace aquapool::bench::coherence
