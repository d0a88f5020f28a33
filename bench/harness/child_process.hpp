#pragma once
// Child processes the bench starts (aquapoold, the animator, render nodes). Every
// child is put in one process group registry so that exit, an exception or Ctrl-C
// reaps all of them: a benchmark run never leaves processes behind.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace aquapool::bench::harness {

struct ChildSpec {
  std::string program;
  std::vector<std::string> args;
  std::vector<std::string> env;  // extra NAME=VALUE entries on top of the bench's own
  std::string netns;             // run inside this network namespace (via `ip netns exec`)
  std::string log_file;          // stdout and stderr go here; empty: /dev/null
};

class ChildProcess {
 public:
  explicit ChildProcess(const ChildSpec& spec);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;

  pid_t pid() const { return pid_; }
  bool running();
  // SIGTERM, then SIGKILL after `grace`; returns the exit status (or -signal).
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));
  // Waits for a child that ends by itself; nullopt on timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// Installs SIGINT/SIGTERM handlers that kill every live child and exit; call once.
void reap_children_on_signal();

// The directory of the running executable: sibling binaries are found there.
std::string executable_dir();

// Polls `path` until it holds a port number (written by aquapoold or aquapool-console --port-file).
unsigned short wait_for_port_file(const std::string& path, std::chrono::milliseconds timeout);

}  // namespace aquapool::bench::harness
