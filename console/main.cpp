// aquapool-console: a web page that shows, from one seat, what every display of a
// room shows right now and whether the room is in step (docs/CONSOLE.md).

#include <iostream>
#include <map>
#include <memory>

#include <boost/asio/ip/address.hpp>
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "client/server_address.hpp"
#include "console/console_server.hpp"
#include "console/node_status_feed.hpp"
#include "console/room_sampler.hpp"
#include "console/tap_display_source.hpp"
#include "server/port_file.hpp"
#include "server/token_file.hpp"

namespace {

using namespace aquapool;

int run(int argc, char** argv) {
  CLI::App app{"aquapool-console: the room's displays, live, in a browser"};
  std::string config;
  console::ConsoleServerOptions server;
  std::string token_file, port_file;
  std::string run_id = "room";
  std::string pool_server;
  int stale_ms = 1000;
  std::string log_level = "info";
  app.add_option("--config", config, "room (cluster) config, e.g. deploy/aqua-room.json")->required();
  app.add_option("--listen", server.listen, "address to serve on; beyond loopback it needs --token-file")
      ->capture_default_str();
  app.add_option("--port", server.port, "HTTP and WebSocket port (0: any free one)")->capture_default_str();
  app.add_option("--token-file", token_file, "the room's token: the page asks for it (login) before it shows the room");
  app.add_option("--run-id", run_id, "display NAME's frames are in the tap aquapool-<run id>-NAME")->capture_default_str();
  app.add_option("--server", pool_server,
                 "the room's aquapoold HOST:PORT: the nodes' sync mode, fps and stops (node-status pool), with "
                 "--token-file's token");
  app.add_option("--stale-after-ms", stale_ms, "a display with no new frame for this long is stale")
      ->check(CLI::Range(1, 600000))->capture_default_str();
  app.add_option("--port-file", port_file, "write the bound port number to this file");
  app.add_option("--log-level", log_level, "trace | debug | info | warn | error")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  spdlog::set_level(spdlog::level::from_str(log_level));

  boost::system::error_code ec;
  const auto address = boost::asio::ip::make_address(server.listen, ec);
  if (ec) throw std::runtime_error("--listen wants an IP address, got '" + server.listen + "'");
  if (!token_file.empty()) server.token = server::read_token_file(token_file);
  if (!address.is_loopback() && server.token.empty()) {
    throw std::runtime_error("--listen " + server.listen +
                             " is beyond loopback: give --token-file, so that only those who hold the room's token see it");
  }

  auto room = console::load_console_room(config);
  const auto displays = room.displays.size();
  std::unique_ptr<console::NodeStatusFeed> statuses;
  console::TapDisplaySource::StatusOf status_of;
  if (!pool_server.empty()) {
    auto options = client::options_for_server(pool_server, token_file);
    options.client_name = "aquapool-console";
    statuses = std::make_unique<console::NodeStatusFeed>(options);
    // A node's status slot is its display by default (aquapool-node --status-slot).
    std::map<std::string, std::uint32_t> slots;
    for (std::uint32_t i = 0; i < room.displays.size(); ++i) slots[room.displays[i].name] = i;
    status_of = [&statuses, slots](const std::string& display) -> std::optional<node::NodeStatus> {
      const auto slot = slots.find(display);
      return slot == slots.end() ? std::nullopt : statuses->status(slot->second);
    };
  }
  console::TapDisplaySource source(run_id, status_of);
  console::RoomSampler sampler(std::move(room), source,
                               {.stale_after = std::chrono::milliseconds(stale_ms)});
  console::ConsoleServer console_server(server, sampler);
  spdlog::info("console: serving http://{}:{}/ ({} displays of {}, frame taps aquapool-{}-NAME{})", server.listen,
               console_server.port(), displays, config, run_id, server.token.empty() ? "" : ", login required");
  spdlog::default_logger()->flush();
  if (!port_file.empty()) server::write_port_file(port_file, console_server.port());
  console_server.run();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "aquapool-console: " << e.what() << "\n";
    return 1;
  }
}
