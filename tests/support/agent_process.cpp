#include "tests/support/agent_process.hpp"

#include <signal.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace aquapool::test {

using namespace std::chrono_literals;

AgentProcess::AgentProcess(std::vector<std::string> extra) : dir_(make_temp_directory("aquapool-agent-test")) {
  std::ofstream(dir_ / "token") << kToken << "\n";
  argv_ = {AQUAPOOL_AGENT_PATH, "--port-file", (dir_ / "port").string(), "--token-file",
           (dir_ / "token").string(), "--log-dir", (dir_ / "logs").string(), "--name", "test-agent"};
  fixed_args_ = argv_.size();
  add_extra(std::move(extra));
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

void AgentProcess::add_extra(std::vector<std::string> extra) {
  argv_.resize(fixed_args_);
  // An ephemeral port unless told one.
  if (std::find(extra.begin(), extra.end(), "--port") == extra.end()) argv_.insert(argv_.end(), {"--port", "0"});
  for (auto& arg : extra) {
    if (const auto at = arg.find("{dir}"); at != std::string::npos) arg.replace(at, 5, dir_.string());
    argv_.push_back(arg);
  }
}

void AgentProcess::crash_and_start_again(std::optional<std::vector<std::string>> extra) {
  process_->signal(SIGKILL);
  (void)process_->wait(10s);
  process_.reset();
  if (extra) add_extra(std::move(*extra));
  std::filesystem::remove(dir_ / "port");
  start();
}

}  // namespace aquapool::test
