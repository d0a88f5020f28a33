#include "bench/coherence/cluster_run.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/console_process.hpp"
#include "bench/harness/room.hpp"
#include "bench/harness/table.hpp"
#include "client/data_files.hpp"
#include "client/transport_cli.hpp"
#include "node/frame_tap.hpp"

namespace aquapool::bench::coherence {

using harness::ChildProcess;
using harness::Room;
using harness::Table;

namespace {

std::atomic<bool> interrupted{false};
extern "C" void note_interrupt(int) { interrupted = true; }

// Until Ctrl-C (or SIGTERM): then the caller stops the nodes itself, so each removes
// its frame tap and the table is printed, instead of the harness's kill-and-exit.
// A second signal while the room stops takes the harness's way again.
void wait_for_interrupt() {
  struct sigaction action {};
  action.sa_handler = note_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  while (!interrupted) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  harness::reap_children_on_signal();
}

}  // namespace


int run_cluster(const ClusterOptions& o) {
  Room room({.config = o.config, .out_dir = o.out_dir, .update_hz = o.update_hz, .transport = o.transport});
  std::cout << (o.transport.transport == "dds" ? "pools in " : "aquapoold on ") << room.address() << " with the pools of "
            << o.config.string() << "\n";
  if (room.head_tracked()) std::cout << "aquapool-tracker walks the users' heads (the config's 'tracking' section)\n";

  const auto& names = room.displays();
  const std::string run_id = o.run_id.empty() ? "cluster-" + std::to_string(getpid()) : o.run_id;
  std::vector<ChildProcess> nodes;
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::vector<std::string> args = {"--fps", std::to_string(o.fps), "--seconds", std::to_string(o.seconds),
                                     "--out", (o.out_dir / "frames" / names[i]).string(), "--out-every", "15"};
    // The console reads the frames from the taps; without one, no node copies its frames there.
    if (o.console_port) args.insert(args.end(), {"--tap", node::tap_name(run_id, names[i])});
    nodes.emplace_back(room.node_spec(i, args));
    const int sensor = room.display_sensors().at(i);
    std::cout << "node '" << names[i] << "' shows display " << i
              << (sensor >= 0 ? ", head-tracked by sensor " + std::to_string(sensor) : std::string()) << "\n";
  }

  // The console reads the nodes' statuses from aquapoold; over DDS there is none.
  std::optional<harness::RunningConsole> console;
  if (o.console_port) {
    console.emplace(harness::start_console({.config = o.config,
                                            .port = *o.console_port,
                                            .run_id = run_id,
                                            .server = o.transport.transport == "tcp" ? room.address() : "",
                                            .out_dir = o.out_dir}));
    std::cout << "aquapool-console: open " << console->url() << " to see the displays live"
              << (o.seconds > 0 ? "" : " (Ctrl-C stops the room)") << std::endl;
  }

  if (o.seconds == 0) {
    wait_for_interrupt();
    std::cout << "stopping the room\n";
    // A Ctrl-C reaches aquapoold too, and a node's last status write to a server
    // that is going away waits out its request timeout (2 s) before the node exits.
    for (auto& n : nodes) n.stop(std::chrono::seconds(10));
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
  auto* seconds = harness::add_seconds_option(*command, options->seconds, "how long the nodes run (0: until Ctrl-C)");
  command->add_option("--fps", options->fps, "node refresh rate")->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "frames, logs and one PNG per display");
  client::add_transport_choice(*command, options->transport);
  command->add_option("--console-port", options->console_port,
                      "run aquapool-console on 127.0.0.1:PORT beside the room (0: any free port); the room then runs "
                      "until Ctrl-C unless --seconds is given");
  command->add_option("--run-id", options->run_id,
                      "with a console: names the frame taps aquapool-<run id>-<display> (default: cluster-<pid>)");
  return {command, [options, seconds] {
            if (options->console_port && seconds->count() == 0) options->seconds = 0;
            return run_cluster(*options);
          }};
}

}  // namespace aquapool::bench::coherence
