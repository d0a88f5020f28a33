#include "bench/room/room_bench.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include "bench/harness/bridged_hosts.hpp"
#include "bench/harness/child_process.hpp"
#include "bench/harness/common_options.hpp"
#include "bench/harness/load_average.hpp"
#include "bench/harness/remote_host.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/stats.hpp"
#include "bench/harness/table.hpp"
#include "client/data_files.hpp"
#include "room/node_status_watch.hpp"
#include "room/room_control.hpp"

namespace aquapool::bench::room {

namespace {

using aquapool::room::NodeStatusWatch;
using aquapool::room::RoomControl;
using Clock = std::chrono::steady_clock;
using harness::BridgedHosts;
using harness::ChildProcess;
using harness::ChildSpec;
using harness::fixed;
using nlohmann::json;

constexpr std::uint16_t kAgentPort = 7500;
constexpr const char* kToken = "room-bench-token";
constexpr auto kDrawLimit = std::chrono::seconds(60);  // OSMesa's start on a loaded machine

double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

std::string host_name(std::uint32_t i) { return "h" + std::to_string(i); }

// Display i on host (i + 1) mod hosts: the server's host shows some too, as a
// control machine with a screen would.
json room_config(const RoomBenchOptions& o, const BridgedHosts& network) {
  json room;
  room["hosts"] = json::array();
  for (std::uint32_t h = 0; h < o.hosts; ++h) {
    room["hosts"].push_back({{"name", host_name(h)}, {"agent", network.address(h) + ":" + std::to_string(kAgentPort)}});
  }
  room["server_host"] = host_name(0);
  room["sync"] = o.sync;
  room["scene"] = std::filesystem::absolute(o.scene).string();
  room["server"] = {{"server_name", "room-bench"},
                    {"pools", {{{"name", "projectors"}, {"kind", "projector"}, {"element_count", o.displays}},
                               {{"name", "pipes"}, {"kind", "pipe"}, {"element_count", o.displays}},
                               {{"name", "fan"}, {"kind", "data"}, {"element_count", 1}, {"element_size", 64}}}}};
  room["displays"] = json::array();
  room["pipes"] = json::array();
  room["projectors"] = json::array();
  for (std::uint32_t d = 0; d < o.displays; ++d) {
    room["displays"].push_back({{"name", "wall-" + std::to_string(d)}, {"host", host_name((d + 1) % o.hosts)}});
    room["pipes"].push_back({{"width", 320}, {"height", 240},
                             {"channels", {{{"viewport", {0, 0, 320, 240}}, {"eye", "mono"}, {"projector", d}}}}});
    // A wall of screens side by side, 1.2 m each, seen from 2.5 m.
    const double x = -0.6 * o.displays + 1.2 * d;
    room["projectors"].push_back({{"eye", {0, 1.7, 2.5}}, {"lower_left", {x, 0.8, 0}}, {"lower_right", {x + 1.2, 0.8, 0}},
                                  {"upper_left", {x, 1.7, 0}}});
  }
  return room;
}

// Processes in a namespace other than its agent: what a room left behind.
int leftover_processes(const std::string& netns, pid_t agent) {
  const auto command = "ip netns pids " + netns + " 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return -1;
  int count = 0;
  for (long pid = 0; std::fscanf(pipe, "%ld", &pid) == 1;) {
    // `ip netns exec` replaces itself with the agent: the same pid.
    if (pid != agent) ++count;
  }
  ::pclose(pipe);
  return count;
}

struct Figures {
  double up_s = -1;
  std::vector<double> restart_ms;
  double agent_restart_ms = -1;
  int leftover = 0;
  std::vector<std::string> failures;
};

class RoomBench {
 public:
  RoomBench(const RoomBenchOptions& o, BridgedHosts& network) : o_(o), network_(network) {
    std::filesystem::create_directories(o.out_dir / "logs");
    token_file_ = std::filesystem::absolute(o.out_dir / "token");
    std::ofstream(token_file_) << kToken << "\n";
    room_file_ = std::filesystem::absolute(o.out_dir / "room.json");
    std::ofstream(room_file_) << room_config(o, network).dump(1) << "\n";
    for (std::uint32_t h = 0; h < o.hosts; ++h) {
      // A fresh folder: an agent starts again what its process table holds, and a
      // previous run's would bring that run's room back.
      std::filesystem::remove_all(agent_dir(h));
      agents_.push_back(start_agent(h));
    }
  }

  // The operator's side runs on a thread that entered the first host's namespace:
  // its sockets, and those of the clients it makes, are that host's.
  Figures run() {
    Figures figures;
    std::thread operator_thread([&] {
      try {
        enter_namespace(network_.netns(0));
        measure(figures);
      } catch (const std::exception& e) {
        figures.failures.push_back(e.what());
      }
    });
    operator_thread.join();
    for (std::uint32_t h = 0; h < o_.hosts; ++h) {
      figures.leftover += leftover_processes(network_.netns(h), agents_[h]->pid());
    }
    return figures;
  }

 private:
  std::filesystem::path agent_dir(std::uint32_t h) const { return o_.out_dir / ("agent-" + host_name(h)); }

  std::unique_ptr<ChildProcess> start_agent(std::uint32_t h) {
    ChildSpec agent;
    agent.program = harness::executable_dir() + "/aquapool-agent";
    agent.args = {"--listen", network_.address(h), "--port", std::to_string(kAgentPort), "--token-file",
                  token_file_.string(), "--log-dir", agent_dir(h).string(), "--name",
                  host_name(h)};
    agent.netns = network_.netns(h);
    // A log a start: the agent started again must not overwrite its first life's.
    const auto log = o_.out_dir / "logs" / ("agent-" + host_name(h) + "." + std::to_string(++starts_[h]) + ".log");
    agent.log_file = log.string();
    auto process = std::make_unique<ChildProcess>(agent);
    wait_for_agent(h, log);
    return process;
  }

  // The agent says it listens in its log; polling its port from here would need the
  // namespace.
  static void wait_for_agent(std::uint32_t h, const std::filesystem::path& log) {
    const auto deadline = Clock::now() + std::chrono::seconds(20);
    for (;;) {
      std::ifstream in(log);
      std::stringstream text;
      text << in.rdbuf();
      if (text.str().find("listening on") != std::string::npos) return;
      if (Clock::now() > deadline) throw std::runtime_error("the agent of " + host_name(h) + " did not start: " + log.string());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  static void enter_namespace(const std::string& netns) {
    const auto path = "/var/run/netns/" + netns;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::setns(fd, CLONE_NEWNET) != 0) throw std::runtime_error("cannot enter " + path);
    ::close(fd);
  }

  void measure(Figures& figures) {
    aquapool::room::ControlOptions control;
    control.token = kToken;
    control.caller = "room-bench";
    control.draw_timeout = kDrawLimit;
    RoomControl room(room_file_, control);
    std::ofstream progress(o_.out_dir / "logs" / "up.log");
    figures.up_s = room.up(progress);
    std::cout << "room: up in " << fixed(figures.up_s, 2) << " s: " << o_.displays << " displays on " << o_.hosts
              << " hosts, aquapoold at " << room.plan().server_address << "\n";

    NodeStatusWatch watch(room.plan().server_address, kToken, Clock::now() + kDrawLimit);
    for (std::uint32_t k = 0; k < o_.kills; ++k) {
      const std::uint32_t display = k % o_.displays;
      const auto ms = kill_node(room, watch, display);
      if (ms < 0) {
        figures.failures.push_back("wall-" + std::to_string(display) + " did not draw again within 60 s of its kill");
      } else {
        figures.restart_ms.push_back(ms);
        std::cout << "room: wall-" << display << " SIGKILLed; drew again after " << fixed(ms, 0) << " ms\n";
      }
    }

    figures.agent_restart_ms = kill_agent(room, watch, 1);
    if (figures.agent_restart_ms < 0) figures.failures.push_back("the displays of h1 did not draw again after its agent's restart");
    else std::cout << "room: agent of h1 SIGKILLed and started again; its displays drew after "
                   << fixed(figures.agent_restart_ms, 0) << " ms\n";

    const auto report = room.down();
    for (const auto& left : report.left) figures.failures.push_back("still running after down: " + left);
    for (const auto& host : report.unreachable) figures.failures.push_back("down: host " + host + " unreachable");
    std::cout << "room: down: " << report.stopped << " process(es) stopped\n";
  }

  // The newest frame count of `display`: a restarted node counts from 0, so a fresh
  // status below it can only be the new process's.
  static std::uint64_t frames_of(const NodeStatusWatch& watch, std::uint32_t display) {
    const auto latest = watch.latest();
    return latest.at(display) ? latest[display]->frames : 0;
  }

  double wait_drawn_again(NodeStatusWatch& watch, const std::vector<std::uint32_t>& displays,
                          std::uint64_t frames_before, Clock::time_point since) {
    const auto missing = watch.wait_fresh(displays, [&](const node::NodeStatus& s) {
      return s.frames > 0 && s.frames < frames_before && !s.stopped;
    }, since + kDrawLimit);
    return missing.empty() ? ms_since(since) : -1;
  }

  double kill_node(RoomControl& room, NodeStatusWatch& watch, std::uint32_t display) {
    const auto name = "wall-" + std::to_string(display);
    pid_t pid = 0;
    for (const auto& row : room.status()) {
      if (row.process.name == name) pid = static_cast<pid_t>(row.pid);
    }
    if (pid <= 0) return -1;
    // Let it draw long enough that a fresh count is clearly below its present one.
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    const auto before = frames_of(watch, display);
    const auto killed = Clock::now();
    ::kill(pid, SIGKILL);
    watch.forget(display);
    return wait_drawn_again(watch, {display}, std::max<std::uint64_t>(before, 2), killed);
  }

  double kill_agent(RoomControl& room, NodeStatusWatch& watch, std::uint32_t host) {
    std::vector<std::uint32_t> displays;
    for (const auto& d : room.config().displays) {
      if (d.host == host_name(host)) displays.push_back(d.pipe);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    std::uint64_t before = UINT64_MAX;
    for (const auto d : displays) before = std::min(before, frames_of(watch, d));
    const auto killed = Clock::now();
    ::kill(agents_[host]->pid(), SIGKILL);  // its processes die with it (PR_SET_PDEATHSIG)
    (void)agents_[host]->wait(std::chrono::seconds(10));
    for (const auto d : displays) watch.forget(d);
    agents_[host] = start_agent(host);
    return wait_drawn_again(watch, displays, std::max<std::uint64_t>(before, 2), killed);
  }

  const RoomBenchOptions& o_;
  BridgedHosts& network_;
  std::filesystem::path token_file_, room_file_;
  std::vector<std::unique_ptr<ChildProcess>> agents_;
  std::map<std::uint32_t, std::size_t> starts_;
};

}  // namespace

int run_room_bench(const RoomBenchOptions& o) {
  std::string reason;
  if (!harness::RemoteHost::available(reason)) {
    std::cout << "room: skipped: " << reason << "\n";
    return kRoomBenchSkipped;
  }
  if (o.hosts < 2) throw std::invalid_argument("--hosts: a room across hosts needs at least 2");
  if (o.sync != "free" && o.sync != "locked" && o.sync != "barrier") {
    throw std::invalid_argument("--sync " + o.sync + ": free, locked or barrier");
  }
  std::vector<std::string> hosts;
  for (std::uint32_t h = 0; h < o.hosts; ++h) hosts.push_back(host_name(h));
  // Subnet 10.208.0.0/24 and the aqp-room prefix are this bench's alone.
  BridgedHosts network("aqp-room", "10.208.0", hosts);
  const auto load = harness::load_average();
  Figures figures;
  {
    RoomBench bench(o, network);
    figures = bench.run();
  }  // the agents stop here, and with them anything of the room they still ran

  harness::Report report(o.out_dir, std::cout);
  const auto restart = harness::summarize(figures.restart_ms);
  harness::Table table({"hosts", "displays", "sync", "up_s", "kills", "restart_ms", "restart_ms_max",
                        "agent_restart_ms", "leftover_processes", "load_at_start"});
  table.add_row({std::to_string(o.hosts), std::to_string(o.displays), o.sync, fixed(figures.up_s, 2),
                 std::to_string(figures.restart_ms.size()), figures.restart_ms.empty() ? "-" : fixed(restart.p50, 0),
                 figures.restart_ms.empty() ? "-" : fixed(restart.max, 0),
                 figures.agent_restart_ms < 0 ? "-" : fixed(figures.agent_restart_ms, 0),
                 std::to_string(figures.leftover), load});
  report.table("room lifecycle through agents: up until every display draws; a SIGKILLed node until it draws again "
               "(median and max); an agent SIGKILLed and started again; processes left after down",
               table, "room.csv");
  report.print_written();
  if (figures.leftover != 0) figures.failures.push_back(std::to_string(figures.leftover) + " process(es) left after down");
  for (const auto& failure : figures.failures) std::cout << "room: FAILED: " << failure << "\n";
  return figures.failures.empty() ? 0 : 1;
}

harness::Command add_room_command(CLI::App& app) {
  const auto options = std::make_shared<RoomBenchOptions>();
  options->scene = client::data_file("scenes/fan.json");
  auto* command = app.add_subcommand(
      "room", "a room across namespace hosts through their agents: up, kill nodes and an agent, down");
  command->add_option("--hosts", options->hosts, "hosts (network namespaces), an agent each")
      ->check(CLI::Range(2u, 8u))->capture_default_str();
  command->add_option("--displays", options->displays, "displays of the room")->check(CLI::Range(1u, 16u))
      ->capture_default_str();
  command->add_option("--kills", options->kills, "node kills, a different display each time")
      ->check(CLI::Range(0u, 100u))->capture_default_str();
  command->add_option("--sync", options->sync, "free | locked | barrier")->capture_default_str();
  command->add_option("--scene", options->scene, "scene the nodes draw")->check(CLI::ExistingFile)->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where the table, CSV, room config and logs go");
  return {command, [options] { return run_room_bench(*options); }};
}

}  // namespace aquapool::bench::room
