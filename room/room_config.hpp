#pragma once
// A room: one pool server and one node per display, spread over hosts (docs/ROOM.md is
// the reference of every field). Parsing checks everything that can be checked
// without starting anything, strictly: an unknown field is an error, and every error
// names its JSON path, e.g.
//   displays[5]: no pipe element 5 (pipes has 5 elements)
//   projectors[2]: make_camera: screen corners are collinear: ...
// No sockets, no GL, no files but the scene's existence: `aquapool-ctl room check`
// and whatever brings a room up use the same parse.

#include <filesystem>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pools/elements.hpp"

namespace aquapool::room {

class RoomConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Host {
  std::string name;
  std::string agent;  // HOST:PORT of its agent
};

struct Display {
  std::string name;
  std::string host;
  std::uint32_t pipe = 0;  // the pipe element it shows: its place in "displays"
};

struct RoomConfig {
  std::vector<Host> hosts;
  std::string server_host;
  nlohmann::json server;  // aquapoold's config, checked by its own parser
  std::vector<Display> displays;
  std::filesystem::path scene;  // resolved against the room's root (below)
  std::vector<pools::PipeElement> pipes;
  std::vector<pools::ProjectorElement> projectors;
  nlohmann::json pipes_json, projectors_json;  // as written, for the pools
  std::optional<nlohmann::json> tracking;
  std::uint16_t server_port = 7400;  // where aquapoold listens on its host
  std::string sync = "locked";       // every node's --sync: free, locked or barrier
};

// The host a room config without "hosts" runs on.
inline constexpr const char* kDefaultHost = "localhost";
inline constexpr const char* kDefaultAgent = "127.0.0.1:7500";

// `root`: what "scene" is relative to (the folder above the config's, so that
// deploy/aqua-room.json names scenes/fan.json). Throws RoomConfigError "<path>: ...".
RoomConfig parse_room_config(const nlohmann::json& json, const std::filesystem::path& root);

// Reads `file` and parses it with the folder above its own as the root; errors are
// prefixed with the file's name.
RoomConfig load_room_config(const std::filesystem::path& file);

// The same, keeping the file as written beside what it says (the console serves it).
struct LoadedRoom {
  nlohmann::json written;
  RoomConfig config;
};
LoadedRoom load_room_file(const std::filesystem::path& file);

}  // namespace aquapool::room
