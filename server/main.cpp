// aquapoold: the aquapool pool server. See docs/SERVER.md.

#include <CLI/CLI.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <spdlog/spdlog.h>

#include "server/server.hpp"
#include "server/server_config.hpp"
#include "server/port_file.hpp"
#include "server/metrics_exporter.hpp"
#include "server/service_notifier.hpp"
#include "server/token_file.hpp"

namespace {

using namespace aquapool::server;

int run(int argc, char** argv) {
  CLI::App app{"aquapoold: the aquapool virtual-shared-memory pool server"};
  ServerOptions options;
  std::string config_file, token_file, port_file, metrics_port_file, log_level = "info",
              fsync = fsync_policy_name(options.fsync);
  // The flags count milliseconds; their defaults are ServerOptions's.
  const auto in_ms = [](std::chrono::milliseconds duration) { return static_cast<std::uint32_t>(duration.count()); };
  std::uint32_t handshake_ms = in_ms(options.handshake_timeout), write_ms = in_ms(options.write_timeout),
                idle_ms = in_ms(options.idle_timeout), barrier_ms = in_ms(options.barrier_timeout),
                present_lead_ms = in_ms(options.barrier_present_lead), fsync_interval_ms = in_ms(options.fsync_interval);
  std::optional<std::uint16_t> metrics_port;
  app.add_option("--listen", options.listen_address, "address to listen on")->capture_default_str();
  app.add_option("--port", options.port, "TCP port; 0 picks an ephemeral one")->capture_default_str();
  app.add_option("--config", config_file, "JSON config: pools declared up front, roles and rights")
      ->check(CLI::ExistingFile);
  app.add_option("--token-file", token_file, "file holding the shared secret");
  app.add_option("--max-message-size", options.max_message_size, "largest frame in bytes, header included")
      ->check(CLI::Range(4096u, 256u << 20))
      ->capture_default_str();
  app.add_option("--handshake-timeout-ms", handshake_ms, "time a new connection has to authenticate")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--write-timeout-ms", write_ms, "a connection whose write stalls this long is closed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--idle-timeout-ms", idle_ms, "a client silent this long is closed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--barrier-timeout", barrier_ms, "ms a swap barrier waits before releasing whoever arrived")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--barrier-present-lead-ms", present_lead_ms,
                 "a barrier release asks members to present this long after it is sent")
      ->capture_default_str();
  app.add_option("--max-connections", options.max_connections, "connections served at once")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-pools-per-client", options.max_pools_per_client, "pools one client name may allocate")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--journal-dir", options.journal_dir,
                 "keep pools across restarts: journal and snapshot in this directory (docs/JOURNAL.md)");
  app.add_option("--fsync", fsync, "when the journal is fsynced: always (before each ack), everysec, never")
      ->check(CLI::IsMember({"always", "everysec", "never"}))
      ->capture_default_str();
  app.add_option("--fsync-interval-ms", fsync_interval_ms, "the period of --fsync everysec")
      ->check(CLI::Range(1u, 60000u))
      ->capture_default_str();
  app.add_option("--journal-compact-bytes", options.journal_compact_bytes,
                 "compact the journal into a snapshot when it grows beyond this")
      ->check(CLI::Range(std::uint64_t{4096}, std::uint64_t{1} << 40))
      ->capture_default_str();
  app.add_option("--metrics-port", metrics_port, "serve Prometheus metrics on 127.0.0.1:PORT (0: ephemeral)");
  app.add_option("--metrics-port-file", metrics_port_file, "write the metrics port number to this file");
  app.add_option("--port-file", port_file, "write the bound port number to this file");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  spdlog::set_level(spdlog::level::from_str(log_level));
  options.handshake_timeout = std::chrono::milliseconds(handshake_ms);
  options.write_timeout = std::chrono::milliseconds(write_ms);
  options.idle_timeout = std::chrono::milliseconds(idle_ms);
  options.barrier_timeout = std::chrono::milliseconds(barrier_ms);
  options.barrier_present_lead = std::chrono::milliseconds(present_lead_ms);
  options.fsync = fsync == "always" ? FsyncPolicy::Always : fsync == "never" ? FsyncPolicy::Never : FsyncPolicy::EverySecond;
  options.fsync_interval = std::chrono::milliseconds(fsync_interval_ms);
  if (!metrics_port_file.empty() && !metrics_port) throw std::runtime_error("--metrics-port-file needs --metrics-port");
  if (!token_file.empty()) options.token = read_token_file(token_file);
  const ServerConfig config = config_file.empty() ? ServerConfig{} : load_config(config_file, options.max_message_size);
  options.server_name = config.server_name;

  // Run by this one thread only (server/server.hpp); the hint lets Asio skip the
  // wake-ups it would owe other threads.
  boost::asio::io_context io(1);
  Server server(io, options, config);
  // After the server: destroyed before it, while its figures are still there.
  std::optional<MetricsExporter> exporter;
  if (metrics_port) exporter.emplace(io, *metrics_port, [&server] { return server.metrics().samples(); });
  // Stop signals are caught before anyone is told the server is there: a caller that
  // reads the port file (or systemd its READY=1) and stops it at once gets a clean stop.
  ServiceNotifier service(io);
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code& ec, int signal) {
    if (ec) return;
    spdlog::info("signal {} received", signal);
    service.stopping();
    server.stop();
  });
  if (!metrics_port_file.empty()) write_port_file(metrics_port_file, exporter->port());
  if (!port_file.empty()) write_port_file(port_file, server.port());
  service.ready("listening on " + options.listen_address + ":" + std::to_string(server.port()));
  io.run();
  spdlog::info("stopped: {}", server.metrics().summary());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aquapoold: %s\n", e.what());
    return 1;
  }
}
