#pragma once
// Simple counters of what the server did. Touched only from the I/O thread, so plain
// integers suffice; a later issue exposes them.

#include <cstdint>
#include <map>
#include <string>

#include "protocol/error.hpp"

namespace aquapool::server {

struct Metrics {
  std::uint64_t connections_accepted = 0;
  std::uint64_t connections_refused = 0;  // over --max-connections
  std::uint64_t connections_open = 0;
  std::uint64_t auth_failures = 0;
  std::uint64_t commits = 0;
  std::uint64_t bytes_in = 0;
  std::uint64_t bytes_out = 0;
  std::uint64_t updates_shared = 0;     // updates sent from the one buffer encoded per commit
  std::uint64_t updates_coalesced = 0;  // updates built from a dirty set (a busy subscriber)
  std::uint64_t commits_coalesced = 0;  // commits those updates covered
  std::uint64_t slow_disconnects = 0;   // closed by --write-timeout-ms
  std::uint64_t resumes_changes = 0;   // Resume answered with the changes since the held version
  std::uint64_t resumes_snapshot = 0;  // Resume answered with a full snapshot (history gone)
  std::uint64_t barrier_releases = 0;
  std::uint64_t barrier_timeouts = 0;
  std::map<protocol::ErrorCode, std::uint64_t> errors_sent;

  void count_error(protocol::ErrorCode code) { ++errors_sent[code]; }

  // One line for the log, e.g. at shutdown.
  std::string summary() const;
};

}  // namespace aquapool::server
