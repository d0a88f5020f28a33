#include "client/ctl/agent_commands.hpp"

#include <iomanip>

#include "agent/agent_client.hpp"

namespace aquapool::client::ctl {

namespace {

void print_status(const nlohmann::json& reply, std::ostream& out) {
  out << "agent " << reply.value("agent", std::string("?")) << "\n";
  out << std::left << std::setw(16) << "name" << std::setw(10) << "state" << std::setw(9) << "pid" << std::setw(10)
      << "restarts" << std::setw(11) << "last exit" << "command\n";
  for (const auto& p : reply["processes"]) {
    std::string command;
    for (const auto& arg : p["argv"]) command += (command.empty() ? "" : " ") + arg.get<std::string>();
    out << std::left << std::setw(16) << p["name"].get<std::string>() << std::setw(10) << p["state"].get<std::string>()
        << std::setw(9) << p["pid"].get<std::int64_t>() << std::setw(10) << p["restarts"].get<int>() << std::setw(11)
        << (p.contains("last_exit") ? std::to_string(p["last_exit"].get<int>()) : std::string("-")) << command << "\n";
  }
}

}  // namespace

void run_agent_command(const AgentCommand& command, const std::string& token, std::ostream& out) {
  agent::AgentClient agent(command.address, token, "aquapool-ctl");
  if (command.op == "status") return print_status(agent.call({{"op", "status"}}), out);
  if (command.op == "start") {
    const auto reply = agent.call({{"op", "start"}, {"name", command.name}, {"argv", command.argv}, {"restart", command.restart}});
    out << command.name << ": started, pid " << reply["pid"].get<std::int64_t>() << "\n";
    return;
  }
  if (command.op == "stop" || command.op == "restart") {
    agent.call({{"op", command.op}, {"name", command.name}});
    out << command.name << ": " << (command.op == "stop" ? "stopped" : "restarted") << "\n";
    return;
  }
  if (command.op == "logs") {
    out << agent.call({{"op", "logs"}, {"name", command.name}, {"bytes", command.bytes}})["log"].get<std::string>();
    return;
  }
  if (command.op == "stop-all") {
    out << agent.call({{"op", "stop_all"}})["stopped"].get<int>() << " process(es) stopped\n";
    return;
  }
  throw std::runtime_error("agent: unknown command '" + command.op + "'");
}

}  // namespace aquapool::client::ctl
