#pragma once
// Counters and gauges of what the server did. Touched only from the I/O thread, so
// plain integers suffice. samples() is the one list that the shutdown line, the Stats
// reply (aquapool-ctl stats) and the Prometheus endpoint all print.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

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
  // By the flag that set the limit: "max_connections", "handshake_timeout_ms",
  // "max_pools_per_client", "reply_queue" (a client that does not read its replies),
  // "write_timeout_ms" (a slow subscriber).
  std::map<std::string, std::uint64_t, std::less<>> limit_breaches;

  std::uint64_t journal_records = 0;
  std::uint64_t journal_bytes = 0;            // appended since start
  std::uint64_t journal_fsyncs = 0;
  std::uint64_t journal_unsynced_bytes = 0;   // appended but not yet fsynced: the journal's lag
  std::uint64_t journal_size_bytes = 0;       // the journal file now
  std::uint64_t journal_compactions = 0;
  std::uint64_t journal_torn_bytes_dropped = 0;
  std::uint64_t restored_pools = 0;
  std::uint64_t restored_commits = 0;  // journal commits replayed on top of the snapshot
  double restore_seconds = 0;

  void count_error(protocol::ErrorCode code) { ++errors_sent[code]; }
  void count_breach(std::string_view limit) { ++limit_breaches[std::string(limit)]; }

  struct Sample {
    std::string name;    // Prometheus style: aquapool_commits_total, aquapool_errors_total{code="..."}
    double value = 0;  // in the metric's base unit, as Prometheus wants: seconds, bytes
    bool counter = true;  // false: a gauge
    std::string help;
  };
  std::vector<Sample> samples() const;

  // One line for the log, e.g. at shutdown.
  std::string summary() const;
};

}  // namespace aquapool::server
