#pragma once
// An aquapoold the bench starts for one measurement: on loopback (or inside a
// network namespace), on an ephemeral port, stopped and reaped when this goes away.

#include <cstdint>
#include <string>
#include <vector>

#include "bench/harness/child_process.hpp"

namespace aquapool::bench::harness {

struct ServerSpec {
  std::string listen = "127.0.0.1";
  std::string netns;  // empty: this host's namespace
  std::vector<std::string> extra_args;
  std::string log_file;
};

class ServerUnderTest {
 public:
  explicit ServerUnderTest(const ServerSpec& spec);
  ~ServerUnderTest();
  ServerUnderTest(const ServerUnderTest&) = delete;
  ServerUnderTest& operator=(const ServerUnderTest&) = delete;

  std::uint16_t port() const { return port_; }
  pid_t pid() const { return process_.pid(); }
  // User plus system CPU time the server has used so far, in seconds.
  double cpu_seconds() const;

 private:
  std::string port_file_;
  ChildProcess process_;
  std::uint16_t port_ = 0;
};

}  // namespace aquapool::bench::harness
