#pragma once
// A room brought up from a cluster config (deploy/aqua-room.json) on loopback:
// aquapoold with the config's pools and roles, the pipe and projector pools written,
// the animator, and — when the config has a "tracking" section — aquapool-tracker
// walking the users' heads. Render nodes are the caller's: node_spec() says how to
// start display i. Everything stops when the Room goes away.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/child_process.hpp"
#include "bench/server_under_test.hpp"

namespace aquapool::bench {

struct RoomSpec {
  std::filesystem::path config;
  std::filesystem::path out_dir;  // server config, logs
  double update_hz = 30;          // the animator's rate
};

class Room {
 public:
  // Throws std::runtime_error naming the config file and field that is wrong.
  explicit Room(const RoomSpec& spec);

  const std::string& address() const { return address_; }
  const std::vector<std::string>& displays() const { return displays_; }
  // The sensor that display i's first channel's projector names; -1: not tracked.
  const std::vector<int>& display_sensors() const { return display_sensors_; }
  bool head_tracked() const { return tracker_.has_value(); }
  // aquapool-node for display i with the room's scene and server, plus `extra` args.
  ChildSpec node_spec(std::size_t display, const std::vector<std::string>& extra) const;

 private:
  RoomSpec spec_;
  nlohmann::json config_;
  std::filesystem::path scene_;
  std::vector<std::string> displays_;
  std::vector<int> display_sensors_;
  std::optional<ServerUnderTest> server_;
  std::string address_;
  std::optional<ChildProcess> animator_, tracker_;
};

}  // namespace aquapool::bench
