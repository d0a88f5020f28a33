#include "agent/supervisor.hpp"

#include <algorithm>
#include <stdexcept>

namespace aquapool::agent {

std::optional<RestartPolicy> restart_policy_from_name(const std::string& name) {
  if (name == "always") return RestartPolicy::Always;
  if (name == "on-failure") return RestartPolicy::OnFailure;
  if (name == "never") return RestartPolicy::Never;
  return std::nullopt;
}

std::string restart_policy_name(RestartPolicy policy) {
  switch (policy) {
    case RestartPolicy::Always: return "always";
    case RestartPolicy::OnFailure: return "on-failure";
    case RestartPolicy::Never: return "never";
  }
  return "?";
}

std::string state_name(ProcessState state) {
  switch (state) {
    case ProcessState::Starting: return "starting";
    case ProcessState::Running: return "running";
    case ProcessState::Waiting: return "waiting";
    case ProcessState::Failing: return "failing";
    case ProcessState::Exited: return "exited";
    case ProcessState::Stopped: return "stopped";
  }
  return "?";
}

void Supervisor::add(const std::string& name, std::vector<std::string> argv, RestartPolicy policy) {
  if (name.empty()) throw std::invalid_argument("a process needs a name");
  if (argv.empty() || argv.front().empty()) throw std::invalid_argument("process '" + name + "': argv is empty");
  auto& record = processes_[name];
  if (record.state != ProcessState::Stopped && record.state != ProcessState::Exited) {
    throw std::invalid_argument("process '" + name + "' is " + state_name(record.state) + "; stop it first");
  }
  record = ProcessRecord{};
  record.name = name;
  record.argv = std::move(argv);
  record.policy = policy;
  record.state = ProcessState::Starting;
}

void Supervisor::started(const std::string& name, std::int64_t pid, Clock::time_point now) {
  auto& record = processes_.at(name);
  ++record.starts;
  record.state = ProcessState::Running;
  record.pid = pid;
  record.started = now;
}

void Supervisor::exited(std::int64_t pid, int status, Clock::time_point now) {
  for (auto& [name, record] : processes_) {
    if (record.pid != pid || pid == 0) continue;
    record.pid = 0;
    record.last_exit = status;
    if (record.state == ProcessState::Stopped) return;  // asked to stop: stays stopped
    const bool quick = now - record.started < rule_.ran_long_enough;
    record.quick_exits = quick ? record.quick_exits + 1 : 0;
    const bool restart = record.policy == RestartPolicy::Always ||
                         (record.policy == RestartPolicy::OnFailure && status != 0);
    if (!restart) {
      record.state = ProcessState::Exited;
      return;
    }
    // first · 2^(quick exits − 1), capped: 250 ms, 500 ms, 1 s, ... 8 s.
    auto backoff = rule_.first;
    for (int i = 1; i < record.quick_exits && backoff < rule_.longest; ++i) backoff *= 2;
    backoff = std::min(backoff, rule_.longest);
    record.restart_at = now + backoff;
    record.state = record.quick_exits >= rule_.failing_after ? ProcessState::Failing : ProcessState::Waiting;
    return;
  }
}

std::optional<std::int64_t> Supervisor::stop(const std::string& name) {
  const auto found = processes_.find(name);
  if (found == processes_.end()) throw std::invalid_argument("no process '" + name + "'");
  auto& record = found->second;
  record.state = ProcessState::Stopped;
  if (record.pid == 0) return std::nullopt;
  return record.pid;
}

std::vector<std::string> Supervisor::due(Clock::time_point now) const {
  std::vector<std::string> out;
  for (const auto& [name, record] : processes_) {
    const bool waiting = record.state == ProcessState::Waiting || record.state == ProcessState::Failing;
    if ((waiting && record.restart_at <= now) || record.state == ProcessState::Starting) out.push_back(name);
  }
  return out;
}

std::optional<Clock::time_point> Supervisor::next_due() const {
  std::optional<Clock::time_point> next;
  for (const auto& [name, record] : processes_) {
    if (record.state != ProcessState::Waiting && record.state != ProcessState::Failing) continue;
    if (!next || record.restart_at < *next) next = record.restart_at;
  }
  return next;
}

const ProcessRecord* Supervisor::find(const std::string& name) const {
  const auto found = processes_.find(name);
  return found == processes_.end() ? nullptr : &found->second;
}

}  // namespace aquapool::agent
