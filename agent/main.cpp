// aquapool-agent: runs the processes a room gives this host (docs/AGENT.md).
//   aquapool-agent --token-file /etc/aquapool/token --log-dir /var/log/aquapool-agent
//   aquapool-agent --listen 10.0.0.11 --port 7500 --token-file token --log-dir logs
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "agent/agent_server.hpp"
#include "server/metrics_exporter.hpp"
#include "server/port_file.hpp"
#include "server/service_notifier.hpp"
#include "server/token_file.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"aquapool-agent: starts, stops and restarts this host's share of a room"};
  aquapool::agent::AgentOptions options;
  char host[256] = {};
  ::gethostname(host, sizeof(host) - 1);
  options.name = host;
  std::string token_file, port_file, log_level = "info";
  std::uint32_t grace_ms = 5000;
  app.add_option("--name", options.name, "this agent's name in replies (default: the host name)");
  app.add_option("--listen", options.listen, "address to listen on")->capture_default_str();
  app.add_option("--port", options.port, "TCP port; 0 picks an ephemeral one")->capture_default_str();
  app.add_option("--port-file", port_file, "write the bound port number to this file");
  app.add_option("--token-file", token_file, "file holding the shared secret (required)")->required();
  app.add_option("--log-dir", options.log_dir, "where each process's output is kept")->required();
  app.add_option("--log-bytes", options.log_limit, "bytes of a log before it rotates (one older file is kept)")
      ->check(CLI::Range(std::uint64_t{4096}, std::uint64_t{1} << 34))->capture_default_str();
  app.add_option("--stop-grace-ms", grace_ms, "SIGTERM, then SIGKILL after this long")
      ->check(CLI::Range(1u, 600000u))->capture_default_str();
  std::optional<std::uint16_t> metrics_port;
  std::string metrics_port_file;
  app.add_option("--metrics-port", metrics_port, "serve its processes' figures to Prometheus on 127.0.0.1:PORT (0: ephemeral)");
  app.add_option("--metrics-port-file", metrics_port_file, "write the metrics port number to this file");
  app.add_option("--log-level", log_level, "trace | debug | info | warn | error")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  spdlog::set_level(spdlog::level::from_str(log_level));
  options.token = aquapool::server::read_token_file(token_file);
  options.token_file = std::filesystem::absolute(token_file);
  options.stop_grace = std::chrono::milliseconds(grace_ms);
  std::error_code no_exe;
  options.program_dir = std::filesystem::read_symlink("/proc/self/exe", no_exe).parent_path();
  // Its children's output goes to their logs; a caller that vanishes must not kill it.
  std::signal(SIGPIPE, SIG_IGN);
  // A parent may have started it with signals blocked (they are inherited): the ones it
  // waits for must reach it.
  sigset_t wanted;
  sigemptyset(&wanted);
  for (const int s : {SIGINT, SIGTERM, SIGCHLD}) sigaddset(&wanted, s);
  ::sigprocmask(SIG_UNBLOCK, &wanted, nullptr);
  boost::asio::io_context io;
  aquapool::agent::AgentServer agent(io, options);
  if (!metrics_port_file.empty() && !metrics_port) throw std::runtime_error("--metrics-port-file needs --metrics-port");
  std::optional<aquapool::server::MetricsExporter> exporter;
  if (metrics_port) exporter.emplace(io, *metrics_port, [&agent] { return agent.metric_samples(); });
  if (exporter && !metrics_port_file.empty()) aquapool::server::write_port_file(metrics_port_file, exporter->port());
  if (!port_file.empty()) aquapool::server::write_port_file(port_file, agent.port());
  spdlog::info("agent {}: listening on {}:{}, logs in {}", options.name, options.listen, agent.port(),
               options.log_dir.string());
  aquapool::server::ServiceNotifier service(io);
  service.ready("listening on " + options.listen + ":" + std::to_string(agent.port()));
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code& ec, int signal) {
    if (ec) return;
    spdlog::info("agent: signal {}: stopping every process", signal);
    service.stopping();
    agent.stop();
  });
  io.run();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aquapool-agent: %s\n", e.what());
    return 1;
  }
}
