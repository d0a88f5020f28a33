#pragma once
// aquapool-console beside a room the bench brought up (room.hpp): on loopback, reading
// the nodes' frame taps aquapool-<run id>-<display> and, given the room's aquapoold,
// their statuses. It stops with the RunningConsole.

#include <cstdint>
#include <filesystem>
#include <string>

#include "bench/harness/child_process.hpp"

namespace aquapool::bench::harness {

struct ConsoleSpec {
  std::filesystem::path config;
  std::uint16_t port = 0;  // 0: any free port
  std::string run_id;
  std::string server;      // aquapoold's HOST:PORT; empty: no statuses (over DDS)
  std::filesystem::path out_dir;  // its log and port file
};

struct RunningConsole {
  ChildProcess process;
  std::uint16_t port = 0;
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port) + "/"; }
};

// Starts it and waits (10 s at most) for its port; throws std::runtime_error naming
// the log when it does not come up.
RunningConsole start_console(const ConsoleSpec& spec);

}  // namespace aquapool::bench::harness
