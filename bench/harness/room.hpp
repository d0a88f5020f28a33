#pragma once
// A room brought up from a room config (deploy/aqua-room.json, docs/ROOM.md) on
// loopback, on this one host whatever its hosts say:
// aquapoold with the config's pools and roles, the pipe and projector pools written,
// the animator, and — when the config has a "tracking" section — aquapool-tracker
// walking the users' heads. Render nodes are the caller's: node_spec() says how to
// start display i. Everything stops when the Room goes away. The command lines are the
// room plan's (room/room_plan.hpp), as `aquapool-ctl room up` starts them through the
// agents; here the bench starts them itself, on an ephemeral port.
//
// Over DDS there is no aquapoold: this process allocates the pipe and projector pools
// and holds them (a DDS pool's state lives in its writer) for the Room's lifetime.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/harness/child_process.hpp"
#include "bench/harness/server_under_test.hpp"
#include "client/client.hpp"
#include "client/transport_cli.hpp"
#include "room/room_config.hpp"

namespace aquapool::bench::harness {

struct RoomSpec {
  std::filesystem::path config;
  std::filesystem::path out_dir;  // server config, logs
  double update_hz = 30;          // the animator's rate
  client::TransportFlags transport;
};

class Room {
 public:
  // Throws room::RoomConfigError naming the config file and the JSON path that is
  // wrong (room/room_config.hpp), std::runtime_error when something does not start.
  explicit Room(const RoomSpec& spec);

  // Where the pools are: aquapoold's HOST:PORT, or "DDS domain N".
  const std::string& address() const { return address_; }
  const std::vector<std::string>& displays() const { return displays_; }
  // The sensor that display i's first channel's projector names; -1: not tracked.
  const std::vector<int>& display_sensors() const { return display_sensors_; }
  bool head_tracked() const { return tracker_.has_value(); }
  // aquapool-node for display i with the room's scene and server, plus `extra` args.
  ChildSpec node_spec(std::size_t display, const std::vector<std::string>& extra) const;

 private:
  RoomSpec spec_;
  room::RoomConfig config_;
  std::vector<std::string> displays_;
  std::vector<int> display_sensors_;
  std::optional<ServerUnderTest> server_;
  std::unique_ptr<client::Client> publisher_;  // DDS: the pipe and projector pools' writer
  std::string address_;
  std::vector<std::string> transport_args_;
  std::optional<ChildProcess> animator_, tracker_;
};

}  // namespace aquapool::bench::harness
