// aquapoold: the aquapool pool server. See docs/SERVER.md.

#include <CLI/CLI.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <spdlog/spdlog.h>

#include "server/server.hpp"
#include "server/server_config.hpp"
#include "server/token_file.hpp"

namespace {

using namespace aquapool::server;

// Written to a temporary name and renamed, so a reader never sees a partial number.
void write_port_file(const std::filesystem::path& path, std::uint16_t port) {
  const auto temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << port << '\n';
    if (!out.flush()) throw std::runtime_error("cannot write port file " + temporary);
  }
  std::filesystem::rename(temporary, path);
}

int run(int argc, char** argv) {
  CLI::App app{"aquapoold: the aquapool virtual-shared-memory pool server"};
  ServerOptions options;
  std::string config_file, token_file, port_file, log_level = "info";
  std::uint32_t handshake_ms = 5000, write_ms = 10000, idle_ms = 30000, barrier_ms = 1000, present_lead_ms = 0;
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
  if (!token_file.empty()) options.token = read_token_file(token_file);
  const ServerConfig config = config_file.empty() ? ServerConfig{} : load_config(config_file, options.max_message_size);
  options.server_name = config.server_name;

  boost::asio::io_context io;  // run by this one thread only, see server/server.hpp
  Server server(io, options, config);
  if (!port_file.empty()) write_port_file(port_file, server.port());

  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code& ec, int signal) {
    if (ec) return;
    spdlog::info("signal {} received", signal);
    server.stop();
  });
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
