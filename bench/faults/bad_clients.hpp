#pragma once
// Misbehaving clients against a live aquapoold, for `aquapool-bench badclients` and
// its test: each kind runs in a loop on its own thread until stopped, over plain
// sockets (it must be able to send what no aquapool client would), and counts how
// the server answered.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

namespace aquapool::bench::faults {

enum class BadClientKind {
  OversizedLength,     // a header claiming a 4 GiB payload
  Garbage,             // 1 KiB of random bytes
  SilentHandshake,     // connects, reads the challenge, never answers
  ConnectionFlood,     // opens connections up to `flood_connections` and holds them
};

std::string bad_client_name(BadClientKind kind);

struct BadClientCounts {
  std::atomic<std::uint64_t> attempts{0};
  std::atomic<std::uint64_t> closed_by_server{0};   // the server closed (after its Error)
  std::atomic<std::uint64_t> close_ms_max{0};       // slowest close seen, from the last byte sent
  std::atomic<std::uint64_t> refused{0};            // flood connections refused at the limit (Error limit_exceeded)
  std::atomic<std::uint64_t> unanswered{0};         // the server neither answered nor closed in time
};

class BadClients {
 public:
  // Starts one thread per kind against 127.0.0.1:port.
  BadClients(std::uint16_t port, std::vector<BadClientKind> kinds, std::size_t flood_connections = 300);
  ~BadClients();
  BadClients(const BadClients&) = delete;
  BadClients& operator=(const BadClients&) = delete;

  void stop();
  const BadClientCounts& counts(BadClientKind kind) const;

 private:
  void run(BadClientKind kind);
  void flood(BadClientCounts& counts);

  std::uint16_t port_;
  std::size_t flood_connections_;
  std::atomic<bool> stopping_{false};
  BadClientCounts counts_[4];
  std::vector<std::thread> threads_;
};

}  // namespace aquapool::bench::faults
