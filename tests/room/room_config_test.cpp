// The room config checked offline (room/room_config.hpp): a small valid room, the
// project's own AQUA room, and one bad edit per row, each named by its JSON path.
#include "room/room_config.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

namespace aquapool::room {
namespace {

using nlohmann::json;

// Two displays on two hosts; the scene is the project's fan.
json small_room() {
  return json::parse(R"({
    "_comment": "two displays, one projector",
    "hosts": [{"name": "left", "agent": "127.0.0.1:7500"}, {"name": "right", "agent": "10.0.0.2:7500"}],
    "server_host": "left",
    "server": {"pools": [{"name": "projectors", "kind": "projector", "element_count": 1},
                         {"name": "pipes", "kind": "pipe", "element_count": 2},
                         {"name": "sensors", "kind": "sensor", "element_count": 1}]},
    "displays": ["a", {"name": "b", "host": "right"}],
    "scene": "scenes/fan.json",
    "pipes": [{"width": 800, "height": 600, "channels": [{"viewport": [0, 0, 800, 600], "eye": "mono", "projector": 0}]},
              {"width": 1600, "height": 600, "channels": [{"viewport": [0, 0, 800, 600], "eye": "left", "projector": 0},
                                                          {"viewport": [800, 0, 800, 600], "eye": "right", "projector": 0}]}],
    "projectors": [{"eye": [0, 0, 2], "lower_left": [-1, -1, 0], "lower_right": [1, -1, 0], "upper_left": [-1, 1, 0],
                    "sensor": 0}]
  })");
}

RoomConfig parse(const json& room) { return parse_room_config(room, AQUAPOOL_SOURCE_DIR); }

TEST(RoomConfigTest, ASmallRoomParsesWithItsHostsAndDisplays) {
  const auto room = parse(small_room());
  ASSERT_EQ(room.hosts.size(), 2u);
  EXPECT_EQ(room.server_host, "left");
  ASSERT_EQ(room.displays.size(), 2u);
  EXPECT_EQ(room.displays[0].host, "left");  // a display without a host is on the first
  EXPECT_EQ(room.displays[1].host, "right");
  EXPECT_EQ(room.displays[1].pipe, 1u);
  EXPECT_EQ(room.pipes[1].channel_count, 2u);
  EXPECT_EQ(room.scene, std::filesystem::path(AQUAPOOL_SOURCE_DIR) / "scenes/fan.json");
}

TEST(RoomConfigTest, ARoomWithoutHostsRunsOnOneLocalHost) {
  auto room = small_room();
  room.erase("hosts");
  room.erase("server_host");
  room["displays"][1] = "b";
  const auto parsed = parse(room);
  ASSERT_EQ(parsed.hosts.size(), 1u);
  EXPECT_EQ(parsed.hosts[0].name, kDefaultHost);
  EXPECT_EQ(parsed.hosts[0].agent, kDefaultAgent);
  EXPECT_EQ(parsed.server_host, kDefaultHost);
  EXPECT_EQ(parsed.server_port, 7400);  // the defaults of docs/ROOM.md
  EXPECT_EQ(parsed.sync, "locked");
}

TEST(RoomConfigTest, TheProjectsAquaRoomIsValid) {
  const auto room = load_room_config(std::filesystem::path(AQUAPOOL_SOURCE_DIR) / "deploy/aqua-room.json");
  EXPECT_EQ(room.displays.size(), 5u);
  EXPECT_EQ(room.displays[0].name, "table");
  EXPECT_TRUE(room.tracking.has_value());
}

// docs/ROOM.md's examples are rooms the check accepts.
TEST(RoomConfigTest, TheExamplesInTheReferenceAreValid) {
  std::ifstream in(std::filesystem::path(AQUAPOOL_SOURCE_DIR) / "docs/ROOM.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t examples = 0;
  for (auto at = doc.find("```json\n"); at != std::string::npos; at = doc.find("```json\n", at)) {
    const auto begin = at + 8;
    const auto end = doc.find("```", begin);
    ASSERT_NE(end, std::string::npos);
    EXPECT_NO_THROW((void)parse(json::parse(doc.substr(begin, end - begin)))) << "example " << examples;
    ++examples;
    at = end + 3;
  }
  EXPECT_EQ(examples, 2u);
}

struct BadRoom {
  const char* what;
  std::function<void(json&)> edit;
  const char* error;  // the message contains this
};

class BadRoomTest : public testing::TestWithParam<BadRoom> {};

TEST_P(BadRoomTest, IsRefusedNamingItsPath) {
  auto room = small_room();
  GetParam().edit(room);
  try {
    (void)parse(room);
    FAIL() << GetParam().what << ": accepted";
  } catch (const RoomConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().error), std::string::npos) << GetParam().what << ": " << e.what();
  }
}

const BadRoom kBadRooms[] = {
    {"an unknown field", [](json& r) { r["displayz"] = json::array(); }, "displayz: unknown field"},
    {"no displays", [](json& r) { r["displays"] = json::array(); }, "displays: must be a non-empty array"},
    {"a display named twice", [](json& r) { r["displays"][1] = "a"; }, "displays[1]: 'a' names another display too"},
    {"a display without a pipe element",
     [](json& r) { r["displays"].push_back("c"); }, "displays[2]: no pipe element 2 (pipes has 2 elements)"},
    {"a display on an unknown host",
     [](json& r) { r["displays"][1]["host"] = "nowhere"; }, "displays[1].host: no host 'nowhere' in hosts"},
    {"a display object with an unknown field",
     [](json& r) { r["displays"][1]["screen"] = 2; }, "displays[1].screen: unknown field"},
    {"a display that is a number", [](json& r) { r["displays"][0] = 3; }, "displays[0]: must be a name or an object"},
    {"an agent without a port",
     [](json& r) { r["hosts"][1]["agent"] = "10.0.0.2"; }, "hosts[1].agent: '10.0.0.2' is not HOST:PORT"},
    {"an agent on port 0", [](json& r) { r["hosts"][1]["agent"] = "h:0"; }, "hosts[1].agent: 'h:0' is not HOST:PORT"},
    {"a host named twice", [](json& r) { r["hosts"][1]["name"] = "left"; }, "hosts[1].name: 'left' names another host"},
    {"a host with an unknown field",
     [](json& r) { r["hosts"][0]["adress"] = "x"; }, "hosts[0].adress: unknown field"},
    {"a host without an agent", [](json& r) { r["hosts"][0].erase("agent"); }, "hosts[0].agent: missing"},
    {"the server on an unknown host", [](json& r) { r["server_host"] = "x"; }, "server_host: no host 'x' in hosts"},
    {"no server", [](json& r) { r.erase("server"); }, "server: must be aquapoold's config object"},
    {"a display name with a slash", [](json& r) { r["displays"][0] = "../x"; }, "displays[0]: '../x' is not 1 to 64"},
    {"a hidden display name", [](json& r) { r["displays"][0] = ".x"; }, "displays[0]: '.x' is not 1 to 64"},
    {"a display name of 65 letters", [](json& r) { r["displays"][0] = std::string(65, 'a'); },
     "displays[0]: 'aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa' is not 1 to 64"},
    {"an empty display name in an object", [](json& r) { r["displays"][0] = {{"name", ""}}; },
     "displays[0].name: must be a non-empty string"},
    {"a display named like the animator", [](json& r) { r["displays"][0] = "animator"; },
     "displays[0]: 'animator' is the name of the room's animator process"},
    {"a server port of 0", [](json& r) { r["server_port"] = 0; }, "server_port: 0 is not a port of 1..65535"},
    {"a server port too high", [](json& r) { r["server_port"] = 70000; }, "server_port: 70000 is not a port"},
    {"a server port as text", [](json& r) { r["server_port"] = "7400"; }, "server_port: \"7400\" is not a port"},
    {"an unknown sync mode", [](json& r) { r["sync"] = "lockstep"; }, "sync: 'lockstep' is not free, locked or barrier"},
    {"a bad pool kind in the server config",
     [](json& r) { r["server"]["pools"][2]["kind"] = "sensr"; }, "server: pools[2].kind"},
    {"no pipe pool on the server",
     [](json& r) { r["server"]["pools"][1]["name"] = "screens"; }, "server.pools: declares no pipe pool 'pipes'"},
    {"pipes and the pool disagree",
     [](json& r) { r["server"]["pools"][1]["element_count"] = 3; },
     "pipes: lists 2 elements; the server declares 3 for pool 'pipes'"},
    {"a pipe without pixels", [](json& r) { r["pipes"][0]["width"] = 0; }, "pipes[0]: size 0x600 has no pixels"},
    {"a pipe with an unknown field", [](json& r) { r["pipes"][0]["widht"] = 800; }, "pipes[0].widht: unknown field"},
    {"a channel with an unknown field",
     [](json& r) { r["pipes"][0]["channels"][0]["eyes"] = "mono"; }, "pipes[0].channels[0].eyes: unknown field"},
    {"a viewport outside its display",
     [](json& r) { r["pipes"][1]["channels"][1]["viewport"] = json::array({900, 0, 800, 600}); },
     "pipes[1].channels[1].viewport: 800x600 at (900, 0) lies outside the 1600x600 display"},
    {"a channel of a missing projector",
     [](json& r) { r["pipes"][0]["channels"][0]["projector"] = 5; },
     "pipes[0].channels[0].projector: no projector element 5 (projectors has 1 elements)"},
    {"a bad eye name",
     [](json& r) { r["pipes"][0]["channels"][0]["eye"] = "centre"; }, "pipes[0]: invalid_argument: field 'channels[0].eye'"},
    {"a degenerate screen",
     [](json& r) { r["projectors"][0]["upper_left"] = json::array({0, -1, 0}); },
     "projectors[0]: make_camera: screen corners are collinear"},
    {"an eye in the screen plane",
     [](json& r) { r["projectors"][0]["eye"] = json::array({0, 0, 0}); }, "projectors[0]: make_camera: eye"},
    {"near beyond far",
     [](json& r) { r["projectors"][0]["near"] = 10; r["projectors"][0]["far"] = 1; },
     "projectors[0]: make_camera: near_plane must be < far_plane"},
    {"a projector with an unknown field",
     [](json& r) { r["projectors"][0]["fov"] = 60; }, "projectors[0].fov: unknown field"},
    {"a sensor the pool lacks",
     [](json& r) { r["projectors"][0]["sensor"] = 3; }, "projectors[0].sensor: no sensor 3 (pool 'sensors' has 1)"},
    {"no scene", [](json& r) { r.erase("scene"); }, "scene: missing"},
    {"a scene that is not there", [](json& r) { r["scene"] = "scenes/nope.json"; }, "scene: no such file"},
    {"tracking that is not an object", [](json& r) { r["tracking"] = 1; }, "tracking: must be an object"},
};

// "a display named twice" → "ADisplayNamedTwice": stable names ctest can run by.
std::string row_name(const testing::TestParamInfo<BadRoom>& info) {
  std::string name;
  bool upper = true;
  for (const char c : std::string(info.param.what)) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0) {
      upper = true;
    } else {
      name += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
      upper = false;
    }
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Rows, BadRoomTest, testing::ValuesIn(kBadRooms), row_name);

TEST(RoomConfigTest, ABrokenFileIsNamed) {
  try {
    (void)load_room_config("/nonexistent/room.json");
    FAIL();
  } catch (const RoomConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/room.json: cannot read"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aquapool::room
