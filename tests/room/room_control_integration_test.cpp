// A room's lifecycle through a real aquapool-agent on 127.0.0.1 (room/room_control.hpp
// and `aquapool-ctl room`): up until every display draws, status, logs, a restarted
// node drawing again, down leaving nothing running; a room that runs already, a host
// whose agent does not answer, and down after an up that gave up.
#include "room/room_control.hpp"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "agent/agent_client.hpp"
#include "room/node_status_watch.hpp"
#include "tests/support/agent_process.hpp"
#include "tests/support/process.hpp"

namespace aquapool::room {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using test::AgentProcess;

// A port nothing listens on now (bound, then released): aquapoold's and a silent
// agent's.
std::uint16_t unused_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  (void)::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address));
  socklen_t size = sizeof(address);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
  ::close(fd);
  return ntohs(address.sin_port);
}

// Two small displays of the fan scene on the agent's host; `extra_host`: a second
// host, showing the second display, whose agent is at that address.
std::filesystem::path write_room(const std::filesystem::path& dir, const std::string& agent,
                                 const std::string& extra_host = "") {
  json room = json::parse(R"({
    "server": {"pools": [{"name": "projectors", "kind": "projector", "element_count": 1},
                         {"name": "pipes", "kind": "pipe", "element_count": 2},
                         {"name": "fan", "kind": "data", "element_count": 1, "element_size": 64}]},
    "displays": ["wall-0", "wall-1"],
    "sync": "locked",
    "pipes": [{"width": 160, "height": 120, "channels": [{"viewport": [0, 0, 160, 120], "eye": "mono", "projector": 0}]},
              {"width": 160, "height": 120, "channels": [{"viewport": [0, 0, 160, 120], "eye": "mono", "projector": 0}]}],
    "projectors": [{"eye": [0, 0, 2], "lower_left": [-1, -1, 0], "lower_right": [1, -1, 0], "upper_left": [-1, 1, 0]}]
  })");
  room["scene"] = std::string(AQUAPOOL_SOURCE_DIR) + "/scenes/fan.json";
  room["server_port"] = unused_port();
  room["hosts"] = json::array({{{"name", "here"}, {"agent", agent}}});
  if (!extra_host.empty()) {
    room["hosts"].push_back({{"name", "there"}, {"agent", extra_host}});
    room["displays"][1] = {{"name", "wall-1"}, {"host", "there"}};
  }
  const auto file = dir / "room.json";
  std::ofstream(file) << room.dump(1);
  return file;
}

ControlOptions options() {
  ControlOptions o;
  o.token = AgentProcess::kToken;
  o.caller = "room-test";
  o.draw_timeout = 60s;  // a hang guard: every display of a healthy room draws long before
  return o;
}

std::map<std::string, ProcessStatus> by_name(const std::vector<ProcessStatus>& rows) {
  std::map<std::string, ProcessStatus> out;
  for (const auto& row : rows) out.emplace(row.process.name, row);
  return out;
}

json agent_processes(const AgentProcess& agent) {
  agent::AgentClient client(agent.address(), AgentProcess::kToken, "room-test");
  const auto reply = client.call({{"op", "status"}});
  return reply.at("processes");
}

class RoomControlTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_directory("aquapool-room-test"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  test::RunResult ctl(std::vector<std::string> args, const AgentProcess& agent) {
    args.insert(args.begin(), {AQUAPOOL_CTL, "--token-file", agent.token_file().string(), "room"});
    return test::run(args);
  }
  std::filesystem::path dir_;
};

TEST_F(RoomControlTest, UpStatusLogsRestartAndDown) {
  AgentProcess agent;
  const auto file = write_room(dir_, agent.address());

  const auto up = ctl({"up", file.string()}, agent);
  ASSERT_EQ(up.exit_code, 0) << up.output;
  EXPECT_NE(up.output.find("every display draws"), std::string::npos) << up.output;

  RoomControl room(file, options());
  auto status = by_name(room.status());
  ASSERT_EQ(status.size(), 4u);  // aquapoold, the animator, two nodes
  for (const auto& [name, row] : status) EXPECT_EQ(row.state, "running") << name;
  ASSERT_TRUE(status.at("wall-0").node.has_value());  // its node-status: it draws
  EXPECT_GT(status.at("wall-0").node->frames, 0u);
  EXPECT_EQ(status.at("wall-0").node->sync, node::SyncMode::Locked);
  EXPECT_FALSE(status.at("aquapoold").node.has_value());

  const auto printed = ctl({"status", file.string()}, agent);
  EXPECT_EQ(printed.exit_code, 0) << printed.output;
  EXPECT_NE(printed.output.find("wall-1"), std::string::npos) << printed.output;
  EXPECT_NE(printed.output.find("locked"), std::string::npos) << printed.output;

  EXPECT_NE(room.logs("aquapoold", 65536).first.find("listening"), std::string::npos);
  const auto unknown = ctl({"logs", file.string(), "wall-9"}, agent);
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("the room runs no process 'wall-9'"), std::string::npos) << unknown.output;

  // A restarted node draws again: a fresh status with frames counted from its start.
  const auto before = status.at("wall-1").pid;
  NodeStatusWatch watch(room.plan().server_address, AgentProcess::kToken, std::chrono::steady_clock::now() + 20s);
  const auto restarted = ctl({"restart", file.string(), "wall-1"}, agent);
  ASSERT_EQ(restarted.exit_code, 0) << restarted.output;
  watch.forget(1);
  const auto missing = watch.wait_fresh({1}, [&](const node::NodeStatus& s) { return s.frames > 0 && !s.stopped; },
                                        std::chrono::steady_clock::now() + 60s);
  EXPECT_TRUE(missing.empty());
  status = by_name(room.status());
  EXPECT_NE(status.at("wall-1").pid, before);

  const auto down = ctl({"down", file.string()}, agent);
  EXPECT_EQ(down.exit_code, 0) << down.output;
  EXPECT_NE(down.output.find("4 process(es) stopped; 0 left running"), std::string::npos) << down.output;
  for (const auto& p : agent_processes(agent)) {
    EXPECT_EQ(p.at("pid").get<std::int64_t>(), 0) << p.dump();
    EXPECT_EQ(p.at("state"), "stopped") << p.dump();
  }
}

TEST_F(RoomControlTest, UpRefusesARoomThatRunsAlready) {
  AgentProcess agent;
  const auto file = write_room(dir_, agent.address());
  RoomControl room(file, options());
  std::ostringstream progress;
  (void)room.up(progress);
  try {
    (void)room.up(progress);
    ADD_FAILURE() << "brought the room up twice";
  } catch (const RoomControlError& e) {
    EXPECT_NE(std::string(e.what()).find("aquapoold already runs on host here"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(room.down().left.empty());
}

TEST_F(RoomControlTest, AHostWhoseAgentDoesNotAnswerStartsNothing) {
  AgentProcess agent;
  const auto file = write_room(dir_, agent.address(), "127.0.0.1:" + std::to_string(unused_port()));
  RoomControl room(file, options());
  std::ostringstream progress;
  try {
    (void)room.up(progress);
    ADD_FAILURE() << "up with a silent host";
  } catch (const RoomControlError& e) {
    EXPECT_NE(std::string(e.what()).find("host there: agent 127.0.0.1:"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(agent_processes(agent).empty());
  const auto report = room.down();
  EXPECT_EQ(report.unreachable, std::vector<std::string>{"there"});
}

TEST_F(RoomControlTest, DownAfterAnUpThatGaveUpLeavesNothingRunning) {
  AgentProcess agent;
  const auto file = write_room(dir_, agent.address());
  auto impatient = options();
  impatient.draw_timeout = 1ms;  // gives up once the processes are started
  RoomControl room(file, impatient);
  std::ostringstream progress;
  EXPECT_THROW((void)room.up(progress), RoomControlError);
  const auto report = room.down();
  EXPECT_GE(report.stopped, 1);
  EXPECT_TRUE(report.left.empty());
  for (const auto& p : agent_processes(agent)) EXPECT_EQ(p.at("pid").get<std::int64_t>(), 0) << p.dump();
}

}  // namespace
}  // namespace aquapool::room
