// The room plan (room/room_plan.hpp): what runs where, with which command line, in
// which order, from a room config alone.
#include "room/room_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace aquapool::room {
namespace {

using nlohmann::json;

json two_host_room() {
  return json::parse(R"({
    "hosts": [{"name": "control", "agent": "10.0.0.10:7500"}, {"name": "wall", "agent": "10.0.0.11:7500"}],
    "server_host": "control",
    "server_port": 7411,
    "sync": "barrier",
    "server": {"pools": [{"name": "projectors", "kind": "projector", "element_count": 1},
                         {"name": "pipes", "kind": "pipe", "element_count": 2},
                         {"name": "sensors", "kind": "sensor", "element_count": 1}]},
    "displays": [{"name": "left", "host": "wall"}, {"name": "right", "host": "control"}],
    "scene": "scenes/fan.json",
    "pipes": [{"width": 320, "height": 240, "channels": [{"viewport": [0, 0, 320, 240], "eye": "mono", "projector": 0}]},
              {"width": 320, "height": 240, "channels": [{"viewport": [0, 0, 320, 240], "eye": "mono", "projector": 0}]}],
    "projectors": [{"eye": [0, 0, 2], "lower_left": [-1, -1, 0], "lower_right": [1, -1, 0], "upper_left": [-1, 1, 0]}]
  })");
}

RoomPlan plan(const json& room) {
  return plan_room(parse_room_config(room, AQUAPOOL_SOURCE_DIR), {"/etc/aquapool/room.json", 30});
}

bool has_pair(const std::vector<std::string>& argv, const std::string& flag, const std::string& value) {
  for (std::size_t i = 0; i + 1 < argv.size(); ++i) {
    if (argv[i] == flag && argv[i + 1] == value) return true;
  }
  return false;
}

TEST(RoomPlanTest, TheServerComesFirstOnItsHostWithItsConfigAndAJournal) {
  const auto p = plan(two_host_room());
  EXPECT_EQ(p.server_address, "10.0.0.10:7411");  // where the server's host's agent is reached
  const auto& server = p.processes.front();
  EXPECT_EQ(server.kind, ProcessKind::Server);
  EXPECT_EQ(server.host, "control");
  EXPECT_EQ(server.argv.front(), "aquapoold");
  EXPECT_TRUE(has_pair(server.argv, "--listen", "10.0.0.10"));
  EXPECT_TRUE(has_pair(server.argv, "--port", "7411"));
  EXPECT_TRUE(has_pair(server.argv, "--config", "${FILES}/server.json"));
  EXPECT_TRUE(has_pair(server.argv, "--journal-dir", "${FILES}/journal"));
  EXPECT_TRUE(has_pair(server.argv, "--token-file", "${TOKEN_FILE}"));
  ASSERT_TRUE(server.files.contains("server.json"));
  EXPECT_EQ(json::parse(server.files.at("server.json")), two_host_room()["server"]);
}

TEST(RoomPlanTest, EachDisplaysNodeRunsOnItsHostAndReachesTheServer) {
  const auto p = plan(two_host_room());
  ASSERT_EQ(p.processes.size(), 4u);  // aquapoold, the animator, two nodes: no tracking, no tracker
  EXPECT_EQ(p.processes[1].name, "animator");
  EXPECT_TRUE(has_pair(p.processes[1].argv, "--server", "10.0.0.10:7411"));
  const auto& left = p.processes[2];
  EXPECT_EQ(left.name, "left");
  EXPECT_EQ(left.host, "wall");
  EXPECT_EQ(left.display, 0u);
  EXPECT_EQ(left.argv.front(), "aquapool-node");
  EXPECT_TRUE(has_pair(left.argv, "--server", "10.0.0.10:7411"));
  EXPECT_TRUE(has_pair(left.argv, "--display", "0"));
  EXPECT_TRUE(has_pair(left.argv, "--sync", "barrier"));
  EXPECT_TRUE(has_pair(left.argv, "--barrier-members", "2"));  // every display is in the barrier
  EXPECT_TRUE(has_pair(left.argv, "--scene", std::string(AQUAPOOL_SOURCE_DIR) + "/scenes/fan.json"));
  EXPECT_EQ(p.processes[3].host, "control");
  EXPECT_TRUE(has_pair(p.processes[3].argv, "--display", "1"));
  // The first display's node alone keeps a stateful scene's checkpoint.
  EXPECT_TRUE(has_pair(left.argv, "--checkpoint-every", "1800"));
  EXPECT_EQ(std::count(p.processes[3].argv.begin(), p.processes[3].argv.end(), "--checkpoint-every"), 0);
}

TEST(RoomPlanTest, AHeadTrackedRoomRunsTheTrackerOnTheRoomFile) {
  auto room = two_host_room();
  room["tracking"] = json::object();
  room["sync"] = "locked";
  const auto p = plan(room);
  const auto tracker = std::find_if(p.processes.begin(), p.processes.end(),
                                    [](const PlannedProcess& x) { return x.kind == ProcessKind::Tracker; });
  ASSERT_NE(tracker, p.processes.end());
  EXPECT_EQ(tracker->host, "control");
  EXPECT_TRUE(has_pair(tracker->argv, "--config", "/etc/aquapool/room.json"));
  EXPECT_LT(tracker - p.processes.begin(), 3);  // before the nodes
  for (const auto& x : p.processes) {
    if (x.kind == ProcessKind::Node) {
      EXPECT_EQ(std::count(x.argv.begin(), x.argv.end(), "--barrier-members"), 0);
    }
  }
}

TEST(RoomPlanTest, ARelativeRoomFileIsRefused) {
  const auto config = parse_room_config(two_host_room(), AQUAPOOL_SOURCE_DIR);
  try {
    (void)plan_room(config, {"room.json", 30});
    FAIL() << "planned with a relative room file";
  } catch (const RoomConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("room file: 'room.json' must be absolute"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aquapool::room
