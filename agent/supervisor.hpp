#pragma once
// What an agent does with the processes it runs (docs/AGENT.md): start them, and when
// one exits, restart it after a back-off that doubles while it keeps exiting soon after
// its start (never a tight loop), reporting it as failing once that has happened a few
// times in a row; a process that ran long enough starts over at the shortest back-off.
// Pure bookkeeping: no processes, no clock. The agent tells it what happened and when,
// and asks it what to do; times are values.
//
// Not thread-safe; the agent's one I/O thread owns it.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace aquapool::agent {

using Clock = std::chrono::steady_clock;

enum class RestartPolicy { Always, OnFailure, Never };

// "always", "on-failure", "never"; nullopt for anything else.
std::optional<RestartPolicy> restart_policy_from_name(const std::string& name);
std::string restart_policy_name(RestartPolicy policy);

struct BackoffRule {
  std::chrono::milliseconds first{250};
  std::chrono::milliseconds longest{8000};
  std::chrono::milliseconds ran_long_enough{10'000};  // a run this long resets the back-off
  int failing_after = 3;                              // quick exits in a row before "failing"
};

enum class ProcessState {
  Starting,  // to be started now
  Running,
  Waiting,  // exited; restarts at restart_at
  Failing,  // as Waiting, after failing_after quick exits in a row
  Exited,   // exited and, by its policy, stays so
  Stopped,  // stopped on request
};
std::string state_name(ProcessState state);

struct ProcessRecord {
  std::string name;
  std::vector<std::string> argv;
  RestartPolicy policy = RestartPolicy::OnFailure;
  ProcessState state = ProcessState::Stopped;
  std::int64_t pid = 0;               // while Running
  std::uint32_t starts = 0;
  std::optional<int> last_exit;       // exit code, or −signal
  int quick_exits = 0;                // in a row
  Clock::time_point started{};
  Clock::time_point restart_at{};     // while Waiting or Failing
};

class Supervisor {
 public:
  explicit Supervisor(BackoffRule rule = {}) : rule_(rule) {}

  // A new process, or a new command for a stopped or exited one; it is to be started
  // now. Throws std::invalid_argument for an empty name or argv, or a name running.
  void add(const std::string& name, std::vector<std::string> argv, RestartPolicy policy);
  // The agent started it (pid) at `now`.
  void started(const std::string& name, std::int64_t pid, Clock::time_point now);
  // It exited with `status` (exit code, or −signal) at `now`: what happens next.
  void exited(std::int64_t pid, int status, Clock::time_point now);
  // Stopped on request: not restarted. Returns the pid to signal, if it runs.
  std::optional<std::int64_t> stop(const std::string& name);

  // Processes to start by `now` (new ones, and those whose back-off ended): the agent
  // starts them, then calls started().
  std::vector<std::string> due(Clock::time_point now) const;
  // The earliest restart_at of a waiting process, for the agent's timer.
  std::optional<Clock::time_point> next_due() const;

  const ProcessRecord* find(const std::string& name) const;
  const std::map<std::string, ProcessRecord>& processes() const { return processes_; }

 private:
  BackoffRule rule_;
  std::map<std::string, ProcessRecord> processes_;
};

}  // namespace aquapool::agent
