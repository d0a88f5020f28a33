#pragma once
// What a room runs, and where (docs/ROOM.md, "Bringing a room up"): aquapoold on the
// server's host, the animator and — for a head-tracked room — the tracker beside it,
// and one render node per display on the display's host; each a name, a host and a
// command line for that host's agent. Pure: no sockets, no processes; `aquapool-ctl
// room` starts the plan through the agents, and the bench's one-host room starts the
// same command lines itself.
//
// Every host is taken to hold the room's files at the same paths (as an installed
// package does): the scene and the room config the tracker walks. The one file that
// exists only in the room config, aquapoold's config, travels with its start request
// (the agent writes `files` into the process's own folder and puts that folder where
// an argument says ${FILES}); the token is the agent's own (${TOKEN_FILE}: wherever
// that host keeps it, e.g. systemd's credentials folder).

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "room/room_config.hpp"

namespace aquapool::room {

enum class ProcessKind { Server, Animator, Tracker, Node };

struct PlannedProcess {
  std::string name;  // its name on its agent: "aquapoold", "animator", "tracker", or the display's name
  std::string host;
  ProcessKind kind = ProcessKind::Node;
  std::vector<std::string> argv;  // argv[0] a bare binary name: the agent looks beside itself first
  std::map<std::string, std::string> files;  // file name → content, written before it starts
  std::optional<std::uint32_t> display;      // a node's display (its pipe element)
};

struct PlanOptions {
  std::filesystem::path room_file;  // the tracker reads its walk from it
  double update_hz = 30;             // the animator's commit rate
};

struct RoomPlan {
  std::string server_address;  // HOST:PORT of aquapoold, as every node reaches it
  std::vector<PlannedProcess> processes;  // in start order: stop them in reverse
};

// The first display's node writes a stateful scene's checkpoint this often (ticks).
inline constexpr std::uint64_t kCheckpointEveryTicks = 1800;

// Throws RoomConfigError naming the field when a path option is not absolute (another
// host would resolve it against another folder).
RoomPlan plan_room(const RoomConfig& room, const PlanOptions& options);

// HOST:PORT of `host`'s agent; throws RoomConfigError for a host the room lacks.
const std::string& agent_address(const RoomConfig& room, const std::string& host);

// The pieces the bench's one-host room (bench/harness/room.hpp) shares with the plan,
// without the transport arguments (--server, --token-file), which it chooses itself.
std::vector<std::string> animator_args(double update_hz);
std::vector<std::string> tracker_args(const std::filesystem::path& room_file);
std::vector<std::string> node_args(const RoomConfig& room, std::uint32_t display);

}  // namespace aquapool::room
