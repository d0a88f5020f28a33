#include "room/room_plan.hpp"

#include "agent/argv_variables.hpp"

namespace aquapool::room {

namespace {

// The host part of HOST:PORT (room_config.cpp has checked there is a port).
std::string host_part(const std::string& address) { return address.substr(0, address.rfind(':')); }

void require_absolute(const std::filesystem::path& path, const char* what) {
  if (!path.is_absolute()) throw RoomConfigError(std::string(what) + ": '" + path.string() + "' must be absolute");
}

}  // namespace

const std::string& agent_address(const RoomConfig& room, const std::string& host) {
  for (const auto& h : room.hosts) {
    if (h.name == host) return h.agent;
  }
  throw RoomConfigError("no host '" + host + "' in hosts");
}

std::vector<std::string> animator_args(double update_hz) { return {"--rate", std::to_string(update_hz)}; }

std::vector<std::string> tracker_args(const std::filesystem::path& room_file) {
  return {"walk", "--config", room_file.string()};
}

std::vector<std::string> node_args(const RoomConfig& room, std::uint32_t display) {
  return {"--display", std::to_string(display), "--scene", room.scene.string(), "--name",
          room.displays.at(display).name};
}

RoomPlan plan_room(const RoomConfig& room, const PlanOptions& options) {
  require_absolute(options.room_file, "room file");
  require_absolute(room.scene, "scene");

  // aquapoold listens where its host's agent does: the address the room reaches that
  // host at.
  const std::string server_ip = host_part(agent_address(room, room.server_host));
  RoomPlan plan;
  plan.server_address = server_ip + ":" + std::to_string(room.server_port);
  const std::vector<std::string> transport = {"--server", plan.server_address, "--token-file",
                                              agent::kTokenFileVariable};
  const auto with_transport = [&](std::vector<std::string> argv, const std::vector<std::string>& rest) {
    argv.insert(argv.end(), transport.begin(), transport.end());
    argv.insert(argv.end(), rest.begin(), rest.end());
    return argv;
  };

  PlannedProcess server{"aquapoold", room.server_host, ProcessKind::Server, {}, {}, std::nullopt};
  // A journal in its own folder, so that aquapoold restarted by its agent after a crash
  // still holds the pipes and projectors written at `room up` (and the data).
  const std::string files = agent::kFilesVariable;
  server.argv = {"aquapoold", "--listen", server_ip, "--port", std::to_string(room.server_port),
                 "--config", files + "/server.json", "--token-file", agent::kTokenFileVariable,
                 "--journal-dir", files + "/journal"};
  server.files["server.json"] = room.server.dump(1);
  plan.processes.push_back(std::move(server));

  plan.processes.push_back({"animator", room.server_host, ProcessKind::Animator,
                            with_transport({"aquapool-animator"}, animator_args(options.update_hz)), {}, std::nullopt});
  if (room.tracking) {
    // The tracker's own options come before its subcommand's.
    plan.processes.push_back({"tracker", room.server_host, ProcessKind::Tracker,
                              with_transport({"aquapool-tracker"}, tracker_args(options.room_file)), {}, std::nullopt});
  }

  for (const auto& display : room.displays) {
    auto rest = node_args(room, display.pipe);
    rest.insert(rest.end(), {"--sync", room.sync});
    if (room.sync == "barrier") rest.insert(rest.end(), {"--barrier-members", std::to_string(room.displays.size())});
    // One node keeps a stateful scene's checkpoint (snow: docs/SNOW.md), so that any
    // node restarted late replays only from there; a scene without one writes none.
    if (display.pipe == 0) rest.insert(rest.end(), {"--checkpoint-every", std::to_string(kCheckpointEveryTicks)});
    plan.processes.push_back(
        {display.name, display.host, ProcessKind::Node, with_transport({"aquapool-node"}, rest), {}, display.pipe});
  }
  return plan;
}

}  // namespace aquapool::room
