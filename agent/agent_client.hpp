#pragma once
// A caller of an aquapool-agent (docs/AGENT.md): connects, proves it holds the token,
// checks the agent's proof back, then sends requests and returns the replies. Blocking,
// every wait bounded by `timeout`. For aquapool-ctl and the tests.

#include <chrono>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace aquapool::agent {

class AgentClient {
 public:
  // HOST:PORT. Throws std::runtime_error naming the agent: unreachable, not an agent,
  // refused the token, or not holding it itself.
  AgentClient(const std::string& address, const std::string& token, const std::string& caller,
              std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  ~AgentClient();
  AgentClient(const AgentClient&) = delete;
  AgentClient& operator=(const AgentClient&) = delete;

  // The reply; throws std::runtime_error if the agent closes or is silent.
  nlohmann::json request(const nlohmann::json& request);
  // As request(), and throws std::runtime_error with the agent's error unless ok.
  nlohmann::json call(const nlohmann::json& request);

  const std::string& agent_name() const { return agent_name_; }

 private:
  void send_line(const std::string& line);
  nlohmann::json read_line();

  std::string address_;
  int fd_ = -1;
  std::string buffer_;
  std::string agent_name_;
};

}  // namespace aquapool::agent
