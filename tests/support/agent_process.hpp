#pragma once
// A real aquapool-agent on 127.0.0.1 for the tests, in a folder of its own (token,
// port file, logs) removed at the end: an ephemeral port, the test's token.
//
//   test::AgentProcess agent;
//   agent::AgentClient client(agent.address(), test::AgentProcess::kToken, "test");

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tests/support/process.hpp"

namespace aquapool::test {

class AgentProcess {
 public:
  static constexpr const char* kToken = "agent-test-token";

  // `extra`: more agent options, "{dir}" in one standing for its folder. Throws
  // std::runtime_error when it does not listen.
  explicit AgentProcess(std::vector<std::string> extra = {});
  ~AgentProcess();
  AgentProcess(const AgentProcess&) = delete;
  AgentProcess& operator=(const AgentProcess&) = delete;

  // SIGKILLs the agent and starts it again in the same folder, as after a crash;
  // `extra` replaces the options given at first.
  void crash_and_start_again(std::optional<std::vector<std::string>> extra = std::nullopt);

  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  std::uint16_t port() const { return port_; }
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path token_file() const { return dir_ / "token"; }
  Process& process() { return *process_; }

 private:
  void start();
  void add_extra(std::vector<std::string> extra);

  std::filesystem::path dir_;
  std::vector<std::string> argv_;
  std::size_t fixed_args_ = 0;  // argv_ before the extra options
  std::optional<Process> process_;
  std::uint16_t port_ = 0;
};

}  // namespace aquapool::test
