#pragma once
// aquapool-agent's server (docs/AGENT.md): one per host. It listens where it is told
// (loopback by default), admits only callers that prove they hold the token
// (control_protocol.hpp), and starts, stops and restarts the processes they give it,
// restarting those that exit by their policy with a back-off (supervisor.hpp) and
// keeping each one's output in a bounded, rotated log (process_log.hpp).
//
// Runs on one thread: the caller's io_context::run().

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <nlohmann/json.hpp>

#include "agent/process_log.hpp"
#include "agent/process_table_file.hpp"
#include "agent/supervisor.hpp"
#include "server/authenticator.hpp"
#include "server/metrics.hpp"

namespace aquapool::agent {

struct AgentOptions {
  std::string name = "agent";
  std::string listen = "127.0.0.1";
  std::uint16_t port = 7500;  // 0: an ephemeral one
  std::string token;          // required: nothing controls processes without it
  std::filesystem::path token_file;  // where it was read: a process's ${TOKEN_FILE}
  std::filesystem::path log_dir;  // also holds each process's files and the process table
  // Where a bare program name (no '/') is looked for first: the agent's own binaries'
  // folder, so a room's "aquapool-node" is the one installed beside it. Empty: PATH.
  std::filesystem::path program_dir;
  std::uint64_t log_limit = 1 << 20;  // bytes per log before it rotates
  std::chrono::milliseconds stop_grace{5000};  // SIGTERM, then SIGKILL after this
  std::chrono::milliseconds login_timeout{5000};
  BackoffRule backoff;
};

class AgentServer {
 public:
  // Binds at once; throws std::runtime_error naming what failed (no token, the port).
  AgentServer(boost::asio::io_context& io, AgentOptions options);
  ~AgentServer();

  std::uint16_t port() const;
  // Stops every process (SIGTERM, SIGKILL after the grace) and stops listening; the
  // io_context's run() returns once the last process has exited.
  void stop();

  // One request of a logged-in caller: the reply (docs/AGENT.md).
  nlohmann::json handle(const nlohmann::json& request);

  // Its processes' figures for the Prometheus endpoint (docs/AGENT.md, "Metrics"); on
  // the I/O thread.
  std::vector<server::Metrics::Sample> metric_samples() const;

 private:
  class Session;

  void accept();
  void start_due();
  void spawn(const std::string& name);
  void read_output(std::int64_t pid, std::shared_ptr<boost::asio::posix::stream_descriptor> pipe,
                   std::shared_ptr<std::array<char, 4096>> buffer);
  void wait_children();
  void reap();
  void arm_restart_timer();
  void terminate(std::int64_t pid);
  nlohmann::json status() const;
  nlohmann::json start(const nlohmann::json& request);
  nlohmann::json logs(const nlohmann::json& request) const;
  void save_table() const;
  void resume();

  boost::asio::io_context& io_;
  AgentOptions options_;
  server::Authenticator authenticator_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::signal_set children_;
  boost::asio::steady_timer restart_timer_;
  Supervisor supervisor_;
  std::map<std::string, std::unique_ptr<ProcessLog>> logs_;
  std::map<std::int64_t, std::string> running_;  // pid → name, until reaped
  std::map<std::int64_t, std::shared_ptr<boost::asio::steady_timer>> kill_timers_;  // SIGKILL after the grace
  std::vector<std::weak_ptr<Session>> sessions_;  // closed by stop()
  bool stopping_ = false;
};

}  // namespace aquapool::agent
