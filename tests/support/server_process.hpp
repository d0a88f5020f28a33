#pragma once
// A real aquapoold as a child process (tests/support/process.hpp), for integration
// tests. It listens on 127.0.0.1 on an ephemeral port (--port 0 --port-file), so tests
// never race for a port; config and token go into a private temporary directory, and
// the server's output goes to a log file there (log()). The destructor stops the
// server and removes the directory.
//
//   aquapool::test::ServerProcess server({.config_json = R"({"pools": []})", .token = "s3cret"});
//   connect_to(server.port());
//   server.restart();          // same port, fresh process (state not kept)
//   EXPECT_EQ(server.stop(), 0);

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

#include "tests/support/process.hpp"

namespace aquapool::test {

struct ServerProcessOptions {
  std::string config_json{};            // non-empty: written to a file, passed as --config
  std::string token{};                  // non-empty: written to a file, passed as --token-file
  std::vector<std::string> extra_args{};  // appended, e.g. {"--write-timeout-ms", "500"}
};

class ServerProcess {
 public:
  // Starts aquapoold and waits (up to 10 s) until it listens. Throws
  // std::runtime_error with the server's log if it exits or never listens.
  explicit ServerProcess(ServerProcessOptions options = {});
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  std::uint16_t port() const { return port_; }
  pid_t pid() const { return process_->pid(); }
  bool running() { return process_->running(); }

  // Stops the server and starts a new one on the same port.
  void restart();
  // SIGTERM, then SIGKILL after `grace`. Returns the exit status, or -signal if it
  // was killed; stopping a stopped server returns the same status again.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(5000));
  // Sends a signal without waiting (e.g. SIGKILL to simulate a crash, SIGSTOP).
  void signal(int signal_number) { process_->signal(signal_number); }

  std::string log() const;
  const std::filesystem::path& directory() const { return directory_; }

  // The aquapoold binary these tests run.
  static std::string binary();

 private:
  void start();

  ServerProcessOptions options_;
  std::filesystem::path directory_;
  std::optional<Process> process_;  // the one running now, or the last one
  std::uint16_t port_ = 0;
};

// Runs aquapoold with `args` to its end (for start-up errors); kills it after `timeout`.
RunResult run_aquapoold(const std::vector<std::string>& args,
                        std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));

}  // namespace aquapool::test
