// aquapool-relay: the fault relay as a process. See docs/FAULTS.md.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <spdlog/spdlog.h>
#include <thread>

#include "client/stop_signal.hpp"
#include "relay/relay.hpp"

namespace {

using namespace aquapool::relay;

void split_target(const std::string& target, RelayOptions& options) {
  const auto colon = target.rfind(':');
  unsigned port = 0;
  if (colon == std::string::npos || colon == 0 ||
      std::sscanf(target.c_str() + colon + 1, "%u", &port) != 1 || port == 0 || port > 65535) {
    throw std::runtime_error("--target '" + target + "' is not HOST:PORT with a port in 1..65535");
  }
  options.target_host = target.substr(0, colon);
  if (options.target_host.size() > 2 && options.target_host.front() == '[') {
    options.target_host = options.target_host.substr(1, options.target_host.size() - 2);
  }
  options.target_port = static_cast<std::uint16_t>(port);
}

int run(int argc, char** argv) {
  CLI::App app{"aquapool-relay: a TCP relay that delays, stalls, throttles and cuts, driven by a fault script"};
  RelayOptions options;
  std::string target, script_file, port_file, log_level = "info";
  double seconds = 0;
  app.add_option("--listen", options.listen_address, "address to listen on (loopback or a test namespace's)")
      ->capture_default_str();
  app.add_option("--port", options.listen_port, "port; 0 picks an ephemeral one")->capture_default_str();
  app.add_option("--port-file", port_file, "write the bound port here (via a rename)");
  app.add_option("--target", target, "HOST:PORT to forward to")->required();
  app.add_option("--script", script_file, "fault script (docs/FAULTS.md)")->check(CLI::ExistingFile);
  app.add_option("--seed", options.seed, "seed of the jitter and loss draws")->capture_default_str();
  app.add_option("--seconds", seconds, "stop after this long (0: on SIGTERM/SIGINT only)")
      ->check(CLI::Range(0.0, 86400.0))->capture_default_str();
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::from_str(log_level));
  split_target(target, options);
  // Parsed before listening, so a bad script fails before anyone connects.
  std::optional<FaultScript> script;
  if (!script_file.empty()) script = load_fault_script(script_file);

  Relay relay(options);
  if (!port_file.empty()) {
    const auto temporary = port_file + ".tmp";
    std::ofstream(temporary, std::ios::trunc) << relay.port() << '\n';
    std::filesystem::rename(temporary, port_file);
  }
  spdlog::info("relay: {}:{} → {}:{}", options.listen_address, relay.port(), options.target_host, options.target_port);
  if (script) relay.run_script(std::move(*script));

  aquapool::client::stop_on_signals();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!aquapool::client::stop_requested && (seconds == 0 || std::chrono::steady_clock::now() < deadline)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const auto stats = relay.stats();
  spdlog::info("relay stopped: connections={} to_target={} B to_client={} B chunks_lost={} cuts={} steps={}",
               stats.connections, stats.bytes_to_target, stats.bytes_to_client, stats.chunks_lost, stats.cuts,
               stats.script_steps);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aquapool-relay: %s\n", e.what());
    return 1;
  }
}
