#pragma once
// `aquapool-ctl agent --agent HOST:PORT ...`: one request to an aquapool-agent
// (docs/AGENT.md), its reply printed as a table or as the log.

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace aquapool::client::ctl {

struct AgentCommand {
  std::string address = "127.0.0.1:7500";
  std::string op;  // status, start, stop, restart, logs, stop-all
  std::string name;
  std::vector<std::string> argv;
  std::string restart = "on-failure";
  std::uint64_t bytes = 64 * 1024;
};

// Throws std::runtime_error with the agent's error (or why it could not be reached).
void run_agent_command(const AgentCommand& command, const std::string& token, std::ostream& out);

}  // namespace aquapool::client::ctl
