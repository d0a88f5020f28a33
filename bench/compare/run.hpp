#pragma once
// One run of one compared system: start its publishing side, start the peer
// processes, send warm-up messages until every peer has taken one, then the measured
// messages at a fixed rate, then End until the peers exit — each step bounded — and
// collect the peers' result files.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aquapool::bench::compare {

struct RunPlan {
  std::string system;
  std::uint32_t payload_floats = 0;
  std::uint32_t peers = 0;
  std::vector<std::string> peer_args;  // role and its options, passed to every peer
  bool spread_phases = false;          // peer i of N gets --phase i/N
  // Sends on the CLOCK_MONOTONIC grid of 1/rate_hz (where the displays' frames are
  // too), so every system's writer meets the displays at the same phase.
  bool align_to_clock = false;
  double rate_hz = 60;
  std::uint64_t warmup_messages = 20;
  std::uint64_t measured_messages = 0;
  std::string work_dir;  // logs, ready and result files; created, emptied first
  std::string dds_config;  // aquapool-dds only; empty: the transport's default
};

struct RunOutcome {
  std::vector<std::string> result_files;  // one per peer, in peer order
  std::uint64_t first_measured_sequence = 0;
  std::int64_t first_measured_sent_ns = 0;
  double measured_seconds = 0;   // first to last measured send
  std::uint32_t peers_stopped = 0;  // peers that did not end by themselves in time
  std::vector<double> publish_us;   // how long each measured publish call took in the writer
  // CPU time used from the first measured message until the first End, per measured
  // message, µs: the system's server's (nothing without a server), the writer's (this
  // process's, whose other threads sleep meanwhile) and one peer's (the peers' sum ÷
  // their number), so that a row shows where each message's CPU goes.
  std::optional<double> server_cpu_us_per_message;
  std::optional<double> writer_cpu_us_per_message;
  std::optional<double> peer_cpu_us_per_message;
};

// Throws std::runtime_error naming the system and the step that failed (a server
// that did not start, peers not ready in time, a peer that exited early and why).
RunOutcome run_with_peers(const RunPlan& plan);

}  // namespace aquapool::bench::compare
