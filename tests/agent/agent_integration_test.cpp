// A real aquapool-agent process on 127.0.0.1, driven through AgentClient (and, for the
// replay, through a raw socket): the token, starting, stopping, restarting, back-off,
// logs, and stopping everything.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "agent/agent_client.hpp"
#include "agent/control_protocol.hpp"
#include "protocol/hex.hpp"
#include "tests/support/agent_process.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/server_process.hpp"
#include "tests/support/process.hpp"

namespace aquapool::agent {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

constexpr const char* kToken = test::AgentProcess::kToken;
using test::AgentProcess;

AgentClient client_of(const AgentProcess& agent, const std::string& token = kToken) {
  return AgentClient(agent.address(), token, "agent-test");
}

std::optional<json> process_status(AgentClient& client, const std::string& name) {
  const auto reply = client.call({{"op", "status"}});  // kept: the loop reads into it
  for (const auto& p : reply["processes"]) {
    if (p["name"] == name) return p;
  }
  return std::nullopt;
}

bool alive(std::int64_t pid) { return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) == 0; }

TEST(AgentIntegrationTest, ACallerWithTheWrongTokenIsRefused) {
  AgentProcess agent;
  try {
    (void)client_of(agent, "not-the-token");
    FAIL() << "the agent admitted a wrong token";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("refused us: auth_failed"), std::string::npos) << e.what();
  }
  EXPECT_NE(agent.process().output().find("refused agent-test"), std::string::npos) << agent.process().output();
}

// A line-based raw connection, for what AgentClient never does.
class RawConnection {
 public:
  explicit RawConnection(std::uint16_t port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    timeval tv{10, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) throw std::runtime_error("connect");
  }
  ~RawConnection() { ::close(fd_); }
  void send(const std::string& line) {
    const auto data = line + "\n";
    (void)!::write(fd_, data.data(), data.size());
  }
  std::optional<json> receive() {
    std::string line;
    char c = 0;
    while (::recv(fd_, &c, 1, 0) == 1) {
      if (c == '\n') return json::parse(line);
      line += c;
    }
    return std::nullopt;
  }

 private:
  int fd_;
};

TEST(AgentIntegrationTest, AProofRecordedOnOneConnectionIsRefusedOnTheNext) {
  AgentProcess agent;
  std::string recorded;
  {
    RawConnection first(agent.port());
    const auto hello = first.receive();
    ASSERT_TRUE(hello);
    const auto nonce = protocol::from_hex<protocol::kNonceSize>((*hello)["nonce"].get<std::string>());
    ASSERT_TRUE(nonce);
    protocol::Nonce mine{};
    mine[0] = 7;
    recorded = login(kToken, "eavesdropped", *nonce, mine).dump();
    first.send(recorded);
    EXPECT_TRUE(first.receive().value()["ok"].get<bool>());  // good on its own connection
  }
  RawConnection second(agent.port());
  ASSERT_TRUE(second.receive());
  second.send(recorded);
  const auto reply = second.receive();
  ASSERT_TRUE(reply);
  EXPECT_FALSE((*reply)["ok"].get<bool>());
  EXPECT_NE((*reply)["error"].get<std::string>().find("auth_failed"), std::string::npos) << reply->dump();
  second.send(json{{"op", "status"}}.dump());
  EXPECT_FALSE(second.receive()) << "the agent answered a request after a refused login";
}

TEST(AgentIntegrationTest, StartsAndStopsAProcess) {
  AgentProcess agent;
  auto client = client_of(agent);
  EXPECT_EQ(client.agent_name(), "test-agent");
  const auto started = client.call({{"op", "start"}, {"name", "sleeper"}, {"argv", {"sleep", "60"}}});
  const auto pid = started["pid"].get<std::int64_t>();
  EXPECT_TRUE(alive(pid));
  EXPECT_EQ(process_status(client, "sleeper").value()["state"], "running");
  client.call({{"op", "stop"}, {"name", "sleeper"}});
  std::optional<json> now;
  ASSERT_TRUE(test::eventually("the agent to see the sleeper exit", [&] {
    now = process_status(client, "sleeper");
    return now && now->contains("last_exit");
  }, {.time = 20s}));
  EXPECT_EQ((*now)["state"], "stopped");
  EXPECT_EQ((*now)["last_exit"], -SIGTERM);
  EXPECT_FALSE(alive(pid));
}

TEST(AgentIntegrationTest, AKilledProcessIsRestarted) {
  AgentProcess agent;
  auto client = client_of(agent);
  const auto first = client.call({{"op", "start"}, {"name", "node"}, {"argv", {"sleep", "60"}}})["pid"].get<std::int64_t>();
  ::kill(static_cast<pid_t>(first), SIGKILL);
  std::optional<json> now;
  ASSERT_TRUE(test::eventually("the node to run again", [&] {
    now = process_status(client, "node");
    return now && (*now)["state"] == "running" && (*now)["pid"].get<std::int64_t>() != first;
  }, {.time = 20s}));
  EXPECT_EQ((*now)["restarts"], 1);
  EXPECT_EQ((*now)["last_exit"], -SIGKILL);
  client.call({{"op", "stop_all"}});
}

TEST(AgentIntegrationTest, AProcessThatExitsAtOnceIsReportedFailingAndKeptInItsLog) {
  AgentProcess agent;
  auto client = client_of(agent);
  client.call({{"op", "start"}, {"name", "broken"}, {"argv", {"sh", "-c", "echo no config; exit 3"}}});
  std::optional<json> now;
  ASSERT_TRUE(test::eventually("the broken process to be failing", [&] {
    now = process_status(client, "broken");
    return now && (*now)["state"] == "failing";
  }, {.time = 30s}));
  EXPECT_EQ((*now)["last_exit"], 3);
  // Failing after the third exit in a row; the back-off (0.25 s, 0.5 s, 1 s, ...) holds the
  // restarts to a handful, however fast the process fails.
  EXPECT_GE((*now)["restarts"].get<int>(), 2);
  EXPECT_LE((*now)["restarts"].get<int>(), 4);
  const auto log = client.call({{"op", "logs"}, {"name", "broken"}})["log"].get<std::string>();
  EXPECT_NE(log.find("no config"), std::string::npos) << log;
  EXPECT_NE(log.find("exited with 3"), std::string::npos) << log;
  client.call({{"op", "stop"}, {"name", "broken"}});
}

TEST(AgentIntegrationTest, LogsAreBoundedOnDisk) {
  AgentProcess agent({"--log-bytes", "65536"});
  auto client = client_of(agent);
  client.call({{"op", "start"}, {"name", "chatty"}, {"restart", "never"},
               {"argv", {"sh", "-c", "yes 'a line of output' | head -c 1000000"}}});
  ASSERT_TRUE(test::eventually("the chatty process to end", [&] {
    const auto now = process_status(client, "chatty");
    return now && (*now)["state"] == "exited";
  }, {.time = 30s}));
  // Its output may still be in the pipe for a moment after it exited.
  ASSERT_TRUE(test::eventually("the log to be rotated", [&] {
    return std::filesystem::exists(agent.dir() / "logs" / "chatty.log.1");
  }, {.time = 10s}));
  EXPECT_LE(std::filesystem::file_size(agent.dir() / "logs" / "chatty.log"), 65536u);
  EXPECT_LE(std::filesystem::file_size(agent.dir() / "logs" / "chatty.log.1"), 65536u);
  const auto tail = client.call({{"op", "logs"}, {"name", "chatty"}, {"bytes", 100}})["log"].get<std::string>();
  EXPECT_EQ(tail.size(), 100u);
}

TEST(AgentIntegrationTest, BadRequestsAreAnsweredNamingTheField) {
  AgentProcess agent;
  auto client = client_of(agent);
  const struct {
    json request;
    const char* error;
  } rows[] = {
      {{{"op", "launch"}}, "unknown op 'launch'"},
      {{{"name", "x"}}, "a request is an object with an 'op'"},
      {{{"op", "start"}, {"name", "x"}}, "start: 'argv' must be a non-empty array of strings"},
      {{{"op", "start"}, {"name", "x"}, {"argv", {1, 2}}}, "start: 'argv' must be an array of strings"},
      {{{"op", "start"}, {"argv", {"true"}}}, "start: 'name' must be 1 to 64 letters"},
      {{{"op", "start"}, {"name", "../escape"}, {"argv", {"true"}}}, "start: 'name' must be 1 to 64 letters"},
      {{{"op", "start"}, {"name", "x"}, {"argv", {"true"}}, {"files", "server.json"}}, "start: 'files' must be an object"},
      {{{"op", "start"}, {"name", "x"}, {"argv", {"true"}}, {"files", {{"a/b", "c"}}}},
       "start: files: 'a/b' is not a plain file name"},
      {{{"op", "start"}, {"name", "x"}, {"argv", {"true"}}, {"files", {{"a", 1}}}},
       "start: files.a: the content must be a string"},
      {{{"op", "start"}, {"name", "x"}, {"argv", {"true"}}, {"restart", "sometimes"}}, "'restart' is 'sometimes'"},
      {{{"op", "stop"}, {"name", "nobody"}}, "no process 'nobody'"},
      {{{"op", "logs"}, {"name", "nobody"}}, "logs: no process 'nobody'"},
  };
  for (const auto& row : rows) {
    const auto reply = client.request(row.request);
    EXPECT_FALSE(reply["ok"].get<bool>()) << row.request.dump();
    EXPECT_NE(reply.value("error", std::string()).find(row.error), std::string::npos) << reply.dump();
  }
  // Still serving after all of them.
  EXPECT_TRUE(client.call({{"op", "status"}})["ok"].get<bool>());
}

TEST(AgentIntegrationTest, SigtermStopsEveryProcessAndTheAgent) {
  AgentProcess agent;
  std::vector<std::int64_t> pids;
  {
    auto client = client_of(agent);
    for (const char* name : {"a", "b", "c"}) {
      pids.push_back(client.call({{"op", "start"}, {"name", name}, {"argv", {"sleep", "60"}}})["pid"].get<std::int64_t>());
    }
  }
  agent.process().signal(SIGTERM);
  EXPECT_EQ(agent.process().wait(20s), 0) << agent.process().output();
  for (const auto pid : pids) EXPECT_FALSE(alive(pid)) << "pid " << pid << " outlived its agent";
}

TEST(AgentIntegrationTest, AKilledAgentTakesItsProcessesWithIt) {
  AgentProcess agent;
  const auto pid = client_of(agent).call({{"op", "start"}, {"name", "orphan"}, {"argv", {"sleep", "60"}}})["pid"]
                       .get<std::int64_t>();
  agent.process().signal(SIGKILL);
  (void)agent.process().wait(10s);
  EXPECT_TRUE(test::eventually("the agent's process to end with it", [&] { return !alive(pid); }, {.time = 20s}));
}

TEST(AgentIntegrationTest, AnAgentStartedAgainStartsWhatItsCallersHadStarted) {
  AgentProcess agent;
  const auto first = client_of(agent).call({{"op", "start"}, {"name", "kept"}, {"argv", {"sleep", "60"}}})["pid"]
                         .get<std::int64_t>();
  client_of(agent).call({{"op", "start"}, {"name", "dropped"}, {"argv", {"sleep", "60"}}});
  client_of(agent).call({{"op", "stop"}, {"name", "dropped"}});
  agent.crash_and_start_again();
  auto client = client_of(agent);
  std::optional<json> kept;
  ASSERT_TRUE(test::eventually("the kept process to run again", [&] {
    kept = process_status(client, "kept");
    return kept && (*kept)["state"] == "running";
  }, {.time = 20s}));
  EXPECT_NE((*kept)["pid"].get<std::int64_t>(), first);
  EXPECT_EQ((*kept)["argv"], json({"sleep", "60"}));
  EXPECT_FALSE(process_status(client, "dropped").has_value());  // stopped before the crash: not started
  EXPECT_TRUE(test::eventually("the first one to have died with its agent", [&] { return !alive(first); }, {.time = 20s}));
  client.call({{"op", "stop_all"}});
}

// A process that ignores the SIGTERM its dying agent leaves it (PR_SET_PDEATHSIG)
// outlives the agent; it must not hold the agent's listening socket, or the agent
// started again could not bind its port.
TEST(AgentIntegrationTest, AProcessThatOutlivesItsAgentDoesNotHoldItsPort) {
  AgentProcess agent;
  const auto stubborn = client_of(agent)
                            .call({{"op", "start"}, {"name", "stubborn"}, {"restart", "never"},
                                   {"argv", {"sh", "-c", "trap '' TERM; sleep 60"}}})["pid"].get<std::int64_t>();
  const auto port = agent.port();
  agent.crash_and_start_again(std::vector<std::string>{"--port", std::to_string(port)});
  EXPECT_EQ(agent.port(), port);
  EXPECT_TRUE(alive(stubborn));  // it did outlive the first agent
  ::kill(-static_cast<pid_t>(stubborn), SIGKILL);
}

TEST(AgentIntegrationTest, AnUnreadableProcessTableIsSetAsideAndNothingStarted) {
  AgentProcess agent;
  client_of(agent).call({{"op", "start"}, {"name", "kept"}, {"argv", {"sleep", "60"}}});
  std::ofstream(agent.dir() / "logs" / "processes.json", std::ios::trunc) << "{\"processes\": [{\"name\": 3}]}";
  agent.crash_and_start_again();
  auto client = client_of(agent);
  EXPECT_TRUE(client.call({{"op", "status"}})["processes"].empty());
  EXPECT_TRUE(std::filesystem::exists(agent.dir() / "logs" / "processes.json.unreadable"));
}

TEST(AgentIntegrationTest, AProcessGetsItsFilesItsTokenFileAndBinariesBesideTheAgent) {
  AgentProcess agent;
  auto client = client_of(agent);
  client.call({{"op", "start"}, {"name", "reader"}, {"restart", "never"},
               {"files", {{"hello.txt", "hello from the room"}}},
               {"argv", {"sh", "-c", "cat ${FILES}/hello.txt; echo; cat ${TOKEN_FILE}"}}});
  ASSERT_TRUE(test::eventually("the reader to end", [&] {
    const auto now = process_status(client, "reader");
    return now && (*now)["state"] == "exited";
  }, {.time = 20s}));
  std::string log;
  ASSERT_TRUE(test::eventually("its output in the log", [&] {
    log = client.call({{"op", "logs"}, {"name", "reader"}})["log"].get<std::string>();
    return log.find(kToken) != std::string::npos;
  }, {.time = 10s}));
  EXPECT_NE(log.find("hello from the room"), std::string::npos) << log;
  EXPECT_TRUE(std::filesystem::exists(agent.dir() / "logs" / "run" / "reader" / "hello.txt"));

  // A bare program name is the one beside the agent (the build's bin/ here), not PATH's.
  client.call({{"op", "start"}, {"name", "ctl"}, {"restart", "never"}, {"argv", {"aquapool-ctl", "--help"}}});
  const auto ctl = process_status(client, "ctl").value();
  EXPECT_EQ(ctl["argv"][0], (std::filesystem::path(AQUAPOOL_AGENT).parent_path() / "aquapool-ctl").string());

  // A running name is refused before its files are touched.
  client.call({{"op", "start"}, {"name", "sleeper"}, {"argv", {"sleep", "60"}}});
  const auto again = client.request({{"op", "start"}, {"name", "sleeper"}, {"argv", {"true"}}});
  EXPECT_NE(again.value("error", std::string()).find("start: 'sleeper' is running; stop it first"), std::string::npos)
      << again.dump();
  client.call({{"op", "stop_all"}});
}

TEST(AgentIntegrationTest, ALogIsFollowedFromTheCountLastSeen) {
  AgentProcess agent;
  auto client = client_of(agent);
  client.call({{"op", "start"}, {"name", "ticker"}, {"argv", {"sh", "-c", "echo one; sleep 1; echo two; sleep 60"}}});
  std::uint64_t end = 0;
  ASSERT_TRUE(test::eventually("the first line", [&] {
    const auto reply = client.call({{"op", "logs"}, {"name", "ticker"}});
    end = reply["end"].get<std::uint64_t>();
    return reply["log"].get<std::string>().find("one") != std::string::npos;
  }, {.time = 20s}));
  std::string next;
  ASSERT_TRUE(test::eventually("the second line", [&] {
    next = client.call({{"op", "logs"}, {"name", "ticker"}, {"since", end}})["log"].get<std::string>();
    return next.find("two") != std::string::npos;
  }, {.time = 20s}));
  EXPECT_EQ(next.find("one"), std::string::npos) << next;  // only what came after
  client.call({{"op", "stop_all"}});
}

// GET over HTTP/1.0 (one answer, then the exposer closes), the whole response.
std::string http_get(std::uint16_t port, const std::string& path) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval timeout{10, 0};  // a hang guard
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
    ::close(fd);
    return "";
  }
  const std::string request = "GET " + path + " HTTP/1.0\r\n\r\n";
  (void)!::write(fd, request.data(), request.size());
  std::string response;
  char chunk[4096];
  for (ssize_t n; (n = ::read(fd, chunk, sizeof(chunk))) > 0;) response.append(chunk, static_cast<std::size_t>(n));
  ::close(fd);
  return response;
}

TEST(AgentIntegrationTest, ServesItsProcessesFiguresToPrometheus) {
  AgentProcess agent({"--metrics-port", "0", "--metrics-port-file", "{dir}/metrics-port"});
  auto client = client_of(agent);
  client.call({{"op", "start"}, {"name", "sleeper"}, {"argv", {"sleep", "60"}}});
  std::uint16_t port = 0;
  std::ifstream(agent.dir() / "metrics-port") >> port;
  ASSERT_NE(port, 0);
  const auto response = http_get(port, "/metrics");
  EXPECT_NE(response.find("aquapool_agent_process_up{name=\"sleeper\"} 1"), std::string::npos) << response;
  EXPECT_NE(response.find("aquapool_agent_processes{state=\"running\"} 1"), std::string::npos) << response;
  EXPECT_NE(response.find("# TYPE aquapool_agent_process_restarts_total counter"), std::string::npos) << response;
#ifdef AQUAPOOL_PROMTOOL_PATH
  const auto body = response.find("\r\n\r\n");
  ASSERT_NE(body, std::string::npos) << response;
  std::ofstream(agent.dir() / "metrics.txt") << response.substr(body + 4);
  const auto lint = test::run({"/bin/sh", "-c", std::string(AQUAPOOL_PROMTOOL_PATH) + " check metrics < " +
                                                    (agent.dir() / "metrics.txt").string()});
  EXPECT_EQ(lint.exit_code, 0) << lint.output;
  EXPECT_EQ(lint.output, "") << "promtool's findings:\n" << lint.output;
#endif
  client.call({{"op", "stop_all"}});
}

// Every family deploy/grafana/aquapool-room.json queries is one that aquapoold or the
// agent serves: a renamed metric cannot leave the dashboard's panels silently empty.
TEST(AgentIntegrationTest, TheRoomDashboardQueriesOnlyFamiliesTheDaemonsServe) {
  AgentProcess agent({"--metrics-port", "0", "--metrics-port-file", "{dir}/metrics-port"});
  client_of(agent).call({{"op", "start"}, {"name", "sleeper"}, {"argv", {"sleep", "60"}}});
  const auto server_port_file = agent.dir() / "server-metrics-port";
  test::ServerProcess server({.extra_args = {"--metrics-port", "0", "--metrics-port-file", server_port_file.string()}});
  std::uint16_t agent_port = 0, server_port = 0;
  std::ifstream(agent.dir() / "metrics-port") >> agent_port;
  std::ifstream(server_port_file) >> server_port;
  {
    // Bytes that are no message: aquapoold answers with an error, so the errors family
    // has a sample to show.
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(server.port());
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
    const std::string junk(64, '\xff');
    (void)!::write(fd, junk.data(), junk.size());
    timeval timeout{10, 0};  // a hang guard: aquapoold closes after its error
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
    char reply[256];
    while (::read(fd, reply, sizeof(reply)) > 0) {
    }
    ::close(fd);
  }
  const auto served = http_get(agent_port, "/metrics") + http_get(server_port, "/metrics");

  std::ifstream in(std::string(AQUAPOOL_SOURCE_DIR) + "/deploy/grafana/aquapool-room.json");
  const auto dashboard = json::parse(in);
  std::size_t checked = 0;
  for (const auto& panel : dashboard.at("panels")) {
    for (const auto& target : panel.at("targets")) {
      const auto expr = target.at("expr").get<std::string>();
      for (std::size_t at = expr.find("aquapool_"); at != std::string::npos; at = expr.find("aquapool_", at + 1)) {
        const auto end = expr.find_first_not_of("abcdefghijklmnopqrstuvwxyz_", at);
        const auto family = expr.substr(at, end - at);
        EXPECT_NE(served.find("# TYPE " + family + " "), std::string::npos)
            << panel.at("title") << ": " << family << " is served by neither daemon";
        ++checked;
        at = end == std::string::npos ? expr.size() : end;
      }
    }
  }
  EXPECT_GE(checked, 10u);
  client_of(agent).call({{"op", "stop_all"}});
}

TEST(AgentIntegrationTest, AquapoolCtlDrivesTheAgent) {
  AgentProcess agent;
  const auto ctl = [&](std::vector<std::string> args) {
    args.insert(args.begin(), {AQUAPOOL_CTL, "--token-file", (agent.dir() / "token").string(), "agent"});
    args.insert(args.begin() + 4, {"--agent", agent.address()});
    return test::run(args);
  };
  const auto started = ctl({"start", "sleeper", "sleep", "60"});
  EXPECT_EQ(started.exit_code, 0) << started.output;
  EXPECT_NE(started.output.find("sleeper: started, pid "), std::string::npos) << started.output;
  const auto status = ctl({"status"});
  EXPECT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("sleeper"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("running"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("sleep 60"), std::string::npos) << status.output;
  const auto stopped = ctl({"stop-all"});
  EXPECT_NE(stopped.output.find("1 process(es) stopped"), std::string::npos) << stopped.output;
  const auto unknown = ctl({"logs", "nobody"});
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("logs: no process 'nobody'"), std::string::npos) << unknown.output;
}

TEST(AgentIntegrationTest, WithoutATokenFileTheAgentDoesNotStart) {
  const auto run = test::run({AQUAPOOL_AGENT, "--log-dir", "/tmp/unused-agent-logs"});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("--token-file is required"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace aquapool::agent
