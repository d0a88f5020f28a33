#include "server/metrics.hpp"

namespace aquapool::server {

std::vector<Metrics::Sample> Metrics::samples() const {
  std::vector<Sample> s = {
      {"aquapool_connections_total", connections_accepted, true, "connections accepted"},
      {"aquapool_connections_refused_total", connections_refused, true, "connections refused by --max-connections"},
      {"aquapool_connections_open", connections_open, false, "connections open now"},
      {"aquapool_auth_failures_total", auth_failures, true, "handshakes refused"},
      {"aquapool_commits_total", commits, true, "write batches committed"},
      {"aquapool_bytes_in_total", bytes_in, true, "bytes read from clients"},
      {"aquapool_bytes_out_total", bytes_out, true, "bytes written to clients"},
      {"aquapool_updates_shared_total", updates_shared, true, "updates sent from the one buffer encoded per commit"},
      {"aquapool_updates_coalesced_total", updates_coalesced, true, "updates that covered several commits"},
      {"aquapool_commits_coalesced_total", commits_coalesced, true, "commits those coalesced updates covered"},
      {"aquapool_slow_disconnects_total", slow_disconnects, true, "subscribers closed by --write-timeout-ms"},
      {"aquapool_resumes_changes_total", resumes_changes, true, "resumes answered with the changes since the held version"},
      {"aquapool_resumes_snapshot_total", resumes_snapshot, true, "resumes answered with a full snapshot"},
      {"aquapool_barrier_releases_total", barrier_releases, true, "swap barrier releases"},
      {"aquapool_barrier_timeouts_total", barrier_timeouts, true, "swap barriers released by timeout"},
      {"aquapool_journal_records_total", journal_records, true, "journal records appended"},
      {"aquapool_journal_bytes_total", journal_bytes, true, "journal bytes appended"},
      {"aquapool_journal_fsyncs_total", journal_fsyncs, true, "journal fsyncs"},
      {"aquapool_journal_unsynced_bytes", journal_unsynced_bytes, false, "journal bytes not yet fsynced (lag)"},
      {"aquapool_journal_size_bytes", journal_size_bytes, false, "size of the journal file"},
      {"aquapool_journal_compactions_total", journal_compactions, true, "journal compactions into a snapshot"},
      {"aquapool_journal_torn_bytes_dropped", journal_torn_bytes_dropped, false, "torn tail cut off at start"},
      {"aquapool_restored_pools", restored_pools, false, "pools restored at start"},
      {"aquapool_restored_commits", restored_commits, false, "journal commits replayed at start"},
      {"aquapool_restore_microseconds", restore_us, false, "time the restore took at start"},
  };
  for (const auto& [code, count] : errors_sent) {
    s.push_back({"aquapool_errors_total{code=\"" + std::string(protocol::error_code_name(code)) + "\"}", count, true,
                 "errors sent, by code"});
  }
  for (const auto& [limit, count] : limit_breaches) {
    s.push_back({"aquapool_limit_breaches_total{limit=\"" + limit + "\"}", count, true, "limit breaches, by limit"});
  }
  return s;
}

std::string Metrics::summary() const {
  std::string line;
  for (const auto& sample : samples()) {
    if (!line.empty()) line += ' ';
    std::string name = sample.name.substr(sizeof("aquapool_") - 1);
    if (const auto total = name.find("_total"); total != std::string::npos) name.erase(total, sizeof("_total") - 1);
    line += name + "=" + std::to_string(sample.value);
  }
  return line;
}

}  // namespace aquapool::server
