#pragma once
// What the agent was asked to run, kept on disk (<log-dir>/processes.json), so that an
// agent started again — after a crash, an upgrade, a reboot — starts the processes its
// callers had started and not stopped (docs/AGENT.md, "When the agent restarts"). Its
// processes die with it (PR_SET_PDEATHSIG), so it restarts them rather than adopting.
// Written whole to a temporary file and renamed over the old one: a crash mid-write
// leaves the previous table.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "agent/supervisor.hpp"

namespace aquapool::agent {

class ProcessTableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WantedProcess {
  std::string name;
  std::vector<std::string> argv;  // as started: files already in place, ${FILES} resolved
  RestartPolicy policy = RestartPolicy::OnFailure;
};

// The processes of `supervisor` that are to run (every state but stopped and exited).
std::vector<WantedProcess> wanted_processes(const Supervisor& supervisor);

void save_process_table(const std::filesystem::path& file, const std::vector<WantedProcess>& processes);
// Empty when there is no file; throws ProcessTableError naming the file and the entry
// for one that is not a table this agent wrote.
std::vector<WantedProcess> load_process_table(const std::filesystem::path& file);

}  // namespace aquapool::agent
