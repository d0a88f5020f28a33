#include "room/room_control.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "agent/agent_client.hpp"
#include "client/client.hpp"
#include "client/server_address.hpp"
#include "room/node_status_watch.hpp"
#include "room/room_pools.hpp"

namespace aquapool::room {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

// The hosts the plan uses, in plan order, each once.
std::vector<std::string> plan_hosts(const RoomPlan& plan) {
  std::vector<std::string> hosts;
  for (const auto& p : plan.processes) {
    if (std::find(hosts.begin(), hosts.end(), p.host) == hosts.end()) hosts.push_back(p.host);
  }
  return hosts;
}

bool is_live(const std::string& state) { return state != "stopped" && state != "exited"; }

// The agent's process entries by name; throws RoomControlError naming the host.
std::map<std::string, json> agent_processes(agent::AgentClient& agent) {
  const auto reply = agent.call({{"op", "status"}});
  std::map<std::string, json> by_name;
  for (const auto& p : reply.at("processes")) by_name[p.at("name").get<std::string>()] = p;
  return by_name;
}

// The caller logged in at `host`'s agent; throws std::runtime_error naming the agent.
std::unique_ptr<agent::AgentClient> connect(const RoomConfig& room, const ControlOptions& options,
                                            const std::string& host) {
  return std::make_unique<agent::AgentClient>(agent_address(room, host), options.token, options.caller);
}

std::string last_lines(const std::string& text, std::size_t lines) {
  std::size_t at = text.size();
  for (std::size_t n = 0; n <= lines && at > 0; ++n) at = text.rfind('\n', at - 1);
  return at == std::string::npos ? text : text.substr(at + 1);
}

}  // namespace

RoomControl::RoomControl(const std::filesystem::path& room_file, ControlOptions options)
    : config_(load_room_config(room_file)),
      plan_(plan_room(config_, {std::filesystem::absolute(room_file), options.update_hz})),
      options_(std::move(options)) {}

const PlannedProcess& RoomControl::process(const std::string& name) const {
  for (const auto& p : plan_.processes) {
    if (p.name == name) return p;
  }
  std::string names;
  for (const auto& p : plan_.processes) names += (names.empty() ? "" : ", ") + p.name;
  throw RoomControlError("the room runs no process '" + name + "' (it runs " + names + ")");
}

double RoomControl::up(std::ostream& out) {
  const auto start = Clock::now();
  const auto deadline = start + options_.draw_timeout;
  const auto agent_of = [&](const std::string& host) {
    try {
      return connect(config_, options_, host);
    } catch (const std::exception& e) {
      throw RoomControlError("host " + host + ": " + e.what());
    }
  };

  // Nothing starts unless every host answers and runs none of the room already.
  std::map<std::string, std::unique_ptr<agent::AgentClient>> agents;
  for (const auto& host : plan_hosts(plan_)) {
    agents[host] = agent_of(host);
    const auto running = agent_processes(*agents[host]);
    for (const auto& p : plan_.processes) {
      const auto found = running.find(p.name);
      if (p.host == host && found != running.end() && is_live(found->second.at("state").get<std::string>())) {
        throw RoomControlError(p.name + " already runs on host " + host + " (" +
                               found->second.at("state").get<std::string>() + ", pid " +
                               std::to_string(found->second.at("pid").get<std::int64_t>()) +
                               "): `room down` first");
      }
    }
  }

  const auto start_process = [&](const PlannedProcess& p) {
    json request = {{"op", "start"}, {"name", p.name}, {"argv", p.argv}, {"restart", "on-failure"}};
    if (!p.files.empty()) request["files"] = p.files;
    json reply;
    try {
      reply = agents.at(p.host)->call(request);
    } catch (const std::exception& e) {
      throw RoomControlError(p.name + " on host " + p.host + ": " + e.what());
    }
    out << "  " << std::left << std::setw(12) << p.name << " started on " << p.host << " (pid "
        << reply.at("pid").get<std::int64_t>() << ")\n";
  };

  std::vector<const PlannedProcess*> nodes;
  for (const auto& p : plan_.processes) {
    if (p.kind == ProcessKind::Node) {
      nodes.push_back(&p);
      continue;
    }
    start_process(p);
    if (p.kind != ProcessKind::Server) continue;
    // The pipes and projectors go in before anything reads them; aquapoold's journal
    // keeps them across its own restarts.
    for (;;) {
      try {
        auto options = client::options_for_server(plan_.server_address, "");
        options.token = options_.token;
        options.client_name = options_.caller;
        options.role = "admin";
        options.clock_sync = false;
        options.reconnect = false;
        client::Client admin(options);
        write_room_pools(admin, config_, RoomPools::Attach);
        break;
      } catch (const std::exception& e) {
        if (Clock::now() >= deadline) {
          throw RoomControlError("aquapoold at " + plan_.server_address + " did not take the pipes and projectors: " +
                                 e.what() + "\n" + last_lines(logs("aquapoold", 4096).first, 5));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
  }
  for (const auto* node : nodes) start_process(*node);

  std::vector<std::uint32_t> slots;
  for (const auto* node : nodes) slots.push_back(*node->display);
  std::vector<std::uint32_t> missing = slots;
  try {
    NodeStatusWatch watch(plan_.server_address, options_.token, deadline);
    // A node that presented before the watch began shows it at its next heartbeat.
    missing = watch.wait_fresh(slots, [](const node::NodeStatus& s) { return s.frames > 0 && !s.stopped; }, deadline);
  } catch (const std::runtime_error& e) {
    throw RoomControlError(std::string("waiting for the displays: ") + e.what());
  }
  if (!missing.empty()) {
    std::ostringstream why;
    why << "no frame within " << options_.draw_timeout.count() << " ms from:";
    for (const auto slot : missing) {
      const auto& name = config_.displays.at(slot).name;
      why << "\n  " << name << " on " << config_.displays.at(slot).host << ":\n" << last_lines(logs(name, 4096).first, 5);
    }
    throw RoomControlError(why.str());
  }
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<ProcessStatus> RoomControl::status() const {
  std::map<std::string, std::map<std::string, json>> by_host;
  std::set<std::string> unreachable;
  for (const auto& host : plan_hosts(plan_)) {
    try {
      by_host[host] = agent_processes(*connect(config_, options_, host));
    } catch (const std::exception&) {
      unreachable.insert(host);
    }
  }
  std::vector<std::optional<node::NodeStatus>> nodes;
  try {
    NodeStatusWatch watch(plan_.server_address, options_.token, Clock::now() + std::chrono::milliseconds(1500));
    nodes = watch.latest();
  } catch (const std::runtime_error&) {
    // No server, or no node has started: the agents' figures alone.
  }
  std::vector<ProcessStatus> rows;
  for (const auto& p : plan_.processes) {
    ProcessStatus row{p, "not started", 0, 0, std::nullopt};
    if (unreachable.contains(p.host)) {
      row.state = "unreachable";
    } else if (const auto found = by_host[p.host].find(p.name); found != by_host[p.host].end()) {
      row.state = found->second.at("state").get<std::string>();
      row.pid = found->second.at("pid").get<std::int64_t>();
      row.restarts = found->second.at("restarts").get<int>();
    }
    // A slot keeps what its node wrote last: shown only while that node runs.
    if (p.display && *p.display < nodes.size() && row.state == "running" && nodes[*p.display] &&
        !nodes[*p.display]->stopped) {
      row.node = nodes[*p.display];
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::pair<std::string, std::uint64_t> RoomControl::logs(const std::string& name, std::uint64_t bytes,
                                                        std::optional<std::uint64_t> since) const {
  const auto& p = process(name);
  try {
    const auto agent = connect(config_, options_, p.host);
    json request = {{"op", "logs"}, {"name", name}, {"bytes", bytes}};
    if (since) request["since"] = *since;
    const auto reply = agent->call(request);
    return {reply.at("log").get<std::string>(), reply.at("end").get<std::uint64_t>()};
  } catch (const std::exception& e) {
    throw RoomControlError(name + " on host " + p.host + ": " + e.what());
  }
}

void RoomControl::restart(const std::string& name) const {
  const auto& p = process(name);
  try {
    const auto agent = connect(config_, options_, p.host);
    const auto running = agent_processes(*agent);
    if (!running.contains(name)) throw RoomControlError("it was never started: `room up` first");
    agent->call({{"op", "restart"}, {"name", name}});
  } catch (const std::exception& e) {
    throw RoomControlError(name + " on host " + p.host + ": " + e.what());
  }
}

DownReport RoomControl::down() const {
  DownReport report;
  const auto hosts = plan_hosts(plan_);
  std::map<std::string, std::unique_ptr<agent::AgentClient>> agents;
  for (const auto& host : hosts) {
    try {
      agents[host] = connect(config_, options_, host);
    } catch (const std::exception&) {
      report.unreachable.push_back(host);
    }
  }
  // Nodes first, aquapoold last: nobody is left reconnecting to a server that is gone.
  for (auto p = plan_.processes.rbegin(); p != plan_.processes.rend(); ++p) {
    if (!agents.contains(p->host)) continue;
    auto& agent = *agents.at(p->host);
    const auto running = agent_processes(agent);
    const auto found = running.find(p->name);
    if (found == running.end() || !is_live(found->second.at("state").get<std::string>())) continue;
    agent.call({{"op", "stop"}, {"name", p->name}});
    ++report.stopped;
  }
  // A stop is a SIGTERM, then SIGKILL after the agent's grace: wait until each process
  // was reaped (its pid is 0 again).
  const auto deadline = Clock::now() + options_.stop_timeout;
  for (;;) {
    report.left.clear();
    for (const auto& [host, agent] : agents) {
      const auto running = agent_processes(*agent);
      for (const auto& p : plan_.processes) {
        const auto found = running.find(p.name);
        if (p.host == host && found != running.end() && found->second.at("pid").get<std::int64_t>() != 0) {
          report.left.push_back(p.name + " on " + host);
        }
      }
    }
    if (report.left.empty() || Clock::now() >= deadline) return report;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

void print_status(const std::vector<ProcessStatus>& status, std::ostream& out) {
  out << std::left << std::setw(12) << "name" << std::setw(12) << "host" << std::setw(13) << "state" << std::setw(9)
      << "pid" << std::setw(10) << "restarts" << std::setw(8) << "fps" << std::setw(10) << "version" << std::setw(8)
      << "missed" << "sync\n";
  for (const auto& row : status) {
    out << std::left << std::setw(12) << row.process.name << std::setw(12) << row.process.host << std::setw(13)
        << row.state << std::setw(9) << row.pid << std::setw(10) << row.restarts;
    if (row.node) {
      std::ostringstream fps;
      fps << std::fixed << std::setprecision(1) << row.node->fps;
      out << std::setw(8) << fps.str() << std::setw(10) << row.node->drawn_version << std::setw(8)
          << row.node->missed_presents << node::sync_mode_name(row.node->sync);
    } else {
      out << std::setw(8) << "-" << std::setw(10) << "-" << std::setw(8) << "-" << "-";
    }
    out << "\n";
  }
}

}  // namespace aquapool::room
