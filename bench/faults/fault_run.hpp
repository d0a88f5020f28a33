#pragma once
// One network-fault scenario against a running aquapoold, as the tests and
// `aquapool-bench faults` run it: a writer and N subscribers reach the server
// through a fault relay, an observer reaches it directly; the writer commits
// without pause while the relay runs the scenario's fault script. Measured: how long
// after the fault ends each subscriber holds the version the server had when it
// ended; whether any acknowledged write is missing from the final state; whether
// every replica converges to the server's final state.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "relay/relay.hpp"

namespace aquapool::bench::faults {

struct FaultScenario {
  std::string name;
  // A fault script (relay/fault_script.hpp) started when the fault starts; the
  // fault ends at its last step, which must leave the relay clear.
  std::string script;
};

// The four: a 1 s blackhole, 75 ± 50 ms delay for 2 s, 50 % loss for 1 s,
// and every connection cut.
std::vector<FaultScenario> standard_fault_scenarios();

struct FaultRunOptions {
  std::string server_host = "127.0.0.1";  // aquapoold with the default roles
  std::uint16_t server_port = 0;
  std::string token;  // the server's, if it has one
  std::string pool = "faults";    // allocated by the run; one fresh name per run
  std::size_t subscribers = 3;
  std::uint32_t elements = 256;  // of 4 floats each
  double write_hz = 100;
  std::chrono::milliseconds settle{500};     // clean running before the fault
  std::chrono::milliseconds give_up{10000};  // recovery bound; a hang guard, not a target
  std::uint64_t seed = 1;
};

struct FaultRunResult {
  std::string scenario;
  std::vector<double> recovery_ms;  // per subscriber; -1: did not recover within give_up
  std::uint64_t version_at_fault_end = 0;
  std::uint64_t final_version = 0;
  std::uint64_t acked_writes = 0;
  std::uint64_t failed_writes = 0;      // timed out or lost with the connection: may or may not have committed
  std::uint64_t lost_acked_writes = 0;  // acknowledged but not in the final state: must be 0
  std::uint64_t versions_went_back = 0; // a subscriber saw a version lower than one it held: must be 0
  std::uint64_t reconnects = 0;         // of the writer and the subscribers together
  bool converged = false;               // every replica equals the server's final state
  relay::RelayStats relay;

  double max_recovery_ms() const;  // -1 when any subscriber did not recover
};

// Throws std::runtime_error for a bad script or when the server cannot be reached.
FaultRunResult run_fault_scenario(const FaultRunOptions& options, const FaultScenario& scenario);

}  // namespace aquapool::bench::faults
