#pragma once
// A room's lifecycle through its hosts' agents (docs/ROOM.md, "Up, status, down"):
// `aquapool-ctl room up|status|logs|restart|down FILE` and the room bench. Each call
// reads the room config, plans it (room_plan.hpp) and talks to the agents and to
// aquapoold; nothing is kept between calls but what the agents hold. Blocking, every
// wait bounded.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "node/node_status.hpp"
#include "room/room_config.hpp"
#include "room/room_plan.hpp"

namespace aquapool::room {

class RoomControlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ControlOptions {
  std::string token;                   // the room's token, as the caller holds it
  std::string caller = "aquapool-ctl";  // its name in the agents' logs
  double update_hz = 30;               // the animator's rate
  std::chrono::milliseconds draw_timeout{30'000};  // up: until every display has drawn
  std::chrono::milliseconds stop_timeout{15'000};  // down: until nothing of the room runs
};

struct ProcessStatus {
  PlannedProcess process;
  std::string state;  // the agent's (running, waiting, failing, exited, stopped), or "not started", "unreachable"
  std::int64_t pid = 0;
  int restarts = 0;
  std::optional<node::NodeStatus> node;  // a node's newest status, if aquapoold could be asked
};

struct DownReport {
  int stopped = 0;                     // processes that were running and were stopped
  std::vector<std::string> left;       // "name on host": still running when the wait ended
  std::vector<std::string> unreachable;  // hosts whose agent did not answer
};

class RoomControl {
 public:
  // Throws RoomConfigError naming the file and the JSON path of what is wrong.
  RoomControl(const std::filesystem::path& room_file, ControlOptions options);

  // Checks that every host's agent answers and runs none of the room's processes,
  // starts aquapoold, writes the pipes and projectors, starts the animator (and the
  // tracker), then the nodes, and waits until every display has presented a frame.
  // Prints progress to `out`; returns the seconds it took. Throws RoomControlError
  // naming the host, process or display that failed (what it started keeps running:
  // `down` stops it).
  double up(std::ostream& out);
  // One entry a planned process, in plan order.
  std::vector<ProcessStatus> status() const;
  // The newest `bytes` of a process's output, and the count to follow it from.
  std::pair<std::string, std::uint64_t> logs(const std::string& name, std::uint64_t bytes,
                                             std::optional<std::uint64_t> since = std::nullopt) const;
  void restart(const std::string& name) const;
  // Stops every process of the room, nodes first, and waits until none runs.
  DownReport down() const;

  const RoomConfig& config() const { return config_; }
  const RoomPlan& plan() const { return plan_; }
  // Throws RoomControlError for a name the room does not run.
  const PlannedProcess& process(const std::string& name) const;

 private:
  RoomConfig config_;
  RoomPlan plan_;
  ControlOptions options_;
};

// `status` as a table, one line a process.
void print_status(const std::vector<ProcessStatus>& status, std::ostream& out);

}  // namespace aquapool::room
