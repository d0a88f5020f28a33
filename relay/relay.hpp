#pragma once
// aquapool's fault relay: a userspace TCP proxy that forwards every connection it
// accepts to one target and imposes a FaultState on both directions (this kernel has
// no netem; see fault_state.hpp for what each fault means on a TCP stream). Tests
// and benches put it between clients and aquapoold; aquapool-relay wraps it as a
// binary, also for use across network namespaces.
//
// Owns one I/O thread. Every public method is thread-safe. Memory is bounded: each
// direction of a connection holds at most `max_held_bytes` (beyond that it stops
// reading, and TCP flow control pushes back on the sender), and at most
// `max_connections` are open (beyond that new ones are closed at once).

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "relay/fault_script.hpp"
#include "relay/fault_state.hpp"

namespace aquapool::relay {

struct RelayOptions {
  std::string listen_address = "127.0.0.1";
  std::uint16_t listen_port = 0;  // 0: an ephemeral port, see Relay::port()
  std::string target_host = "127.0.0.1";
  std::uint16_t target_port = 0;
  std::uint64_t seed = 1;  // jitter and loss draws: one seed, one sequence
  std::size_t max_held_bytes = 4u << 20;
  std::size_t max_connections = 1024;
};

struct RelayStats {
  std::uint64_t connections = 0;  // accepted so far
  std::uint64_t open = 0;
  std::uint64_t bytes_to_target = 0;
  std::uint64_t bytes_to_client = 0;
  std::uint64_t chunks_lost = 0;  // drawn as lost (each stalled for an RTO)
  std::uint64_t cuts = 0;         // connections reset by cut()
  std::uint64_t script_steps = 0;
};

class Relay {
 public:
  // Binds and starts forwarding; throws std::runtime_error naming the address when
  // it cannot listen.
  explicit Relay(RelayOptions options);
  ~Relay();
  Relay(const Relay&) = delete;
  Relay& operator=(const Relay&) = delete;

  std::uint16_t port() const;

  void set_faults(const FaultState& state);
  FaultState faults() const;
  // Resets every open connection (both sides see a connection reset).
  void cut();
  // Runs the script from now, replacing any script that runs; the relay keeps the
  // state the last step left. stop_script() halts it where it is.
  void run_script(FaultScript script);
  void stop_script();
  // True while a script has steps left (a looping script never finishes).
  bool script_running() const;

  RelayStats stats() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aquapool::relay
