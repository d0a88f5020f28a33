#include "tests/support/agent_process.hpp"

#include <signal.h>

#include <fstream>
#include <stdexcept>

namespace aquapool::test {

using namespace std::chrono_literals;

AgentProcess::AgentProcess(std::vector<std::string> extra) : dir_(make_temp_directory("aquapool-agent-test")) {
  std::ofstream(dir_ / "token") << kToken << "\n";
  argv_ = {AQUAPOOL_AGENT_PATH, "--port", "0", "--port-file", (dir_ / "port").string(), "--token-file",
           (dir_ / "token").string(), "--log-dir", (dir_ / "logs").string(), "--name", "test-agent"};
  argv_.insert(argv_.end(), extra.begin(), extra.end());
  start();
}

AgentProcess::~AgentProcess() {
  process_.reset();
  std::filesystem::remove_all(dir_);
}

void AgentProcess::start() {
  process_.emplace(ProcessOptions{.argv = argv_});
  if (!eventually("the agent to listen", [&] { return std::filesystem::exists(dir_ / "port"); }, {.time = 20s})) {
    throw std::runtime_error("the agent did not start: " + process_->output());
  }
  std::ifstream(dir_ / "port") >> port_;
}

void AgentProcess::crash_and_start_again() {
  process_->signal(SIGKILL);
  (void)process_->wait(10s);
  process_.reset();
  std::filesystem::remove(dir_ / "port");
  start();
}

}  // namespace aquapool::test
