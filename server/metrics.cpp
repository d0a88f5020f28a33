#include "server/metrics.hpp"

#include <utility>

#include <fmt/format.h>

namespace aquapool::server {

namespace {

Metrics::Sample counter(std::string name, std::uint64_t count, std::string help) {
  return {std::move(name), static_cast<double>(count), true, std::move(help)};
}
Metrics::Sample gauge(std::string name, double value, std::string help) {
  return {std::move(name), value, false, std::move(help)};
}
Metrics::Sample gauge(std::string name, std::uint64_t count, std::string help) {
  return gauge(std::move(name), static_cast<double>(count), std::move(help));
}

}  // namespace

std::vector<Metrics::Sample> Metrics::samples() const {
  std::vector<Sample> s = {
      counter("aquapool_connections_total", connections_accepted, "connections accepted"),
      counter("aquapool_connections_refused_total", connections_refused, "connections refused by --max-connections"),
      gauge("aquapool_connections_open", connections_open, "connections open now"),
      counter("aquapool_auth_failures_total", auth_failures, "handshakes refused"),
      counter("aquapool_commits_total", commits, "write batches committed"),
      counter("aquapool_bytes_in_total", bytes_in, "bytes read from clients"),
      counter("aquapool_bytes_out_total", bytes_out, "bytes written to clients"),
      counter("aquapool_updates_shared_total", updates_shared, "updates sent from the one buffer encoded per commit"),
      counter("aquapool_updates_coalesced_total", updates_coalesced, "updates that covered several commits"),
      counter("aquapool_commits_coalesced_total", commits_coalesced, "commits those coalesced updates covered"),
      counter("aquapool_slow_disconnects_total", slow_disconnects, "subscribers closed by --write-timeout-ms"),
      counter("aquapool_resumes_changes_total", resumes_changes, "resumes answered with the changes since the held version"),
      counter("aquapool_resumes_snapshot_total", resumes_snapshot, "resumes answered with a full snapshot"),
      counter("aquapool_barrier_releases_total", barrier_releases, "swap barrier releases"),
      counter("aquapool_barrier_timeouts_total", barrier_timeouts, "swap barriers released by timeout"),
      counter("aquapool_journal_records_total", journal_records, "journal records appended"),
      counter("aquapool_journal_bytes_total", journal_bytes, "journal bytes appended"),
      counter("aquapool_journal_fsyncs_total", journal_fsyncs, "journal fsyncs"),
      gauge("aquapool_journal_unsynced_bytes", journal_unsynced_bytes, "journal bytes not yet fsynced (lag)"),
      gauge("aquapool_journal_size_bytes", journal_size_bytes, "size of the journal file"),
      counter("aquapool_journal_compactions_total", journal_compactions, "journal compactions into a snapshot"),
      gauge("aquapool_journal_torn_bytes_dropped", journal_torn_bytes_dropped, "torn tail cut off at start"),
      gauge("aquapool_restored_pools", restored_pools, "pools restored at start"),
      gauge("aquapool_restored_commits", restored_commits, "journal commits replayed at start"),
      gauge("aquapool_restore_seconds", restore_seconds, "time the restore took at start"),
  };
  for (const auto& [code, count] : errors_sent) {
    s.push_back(counter("aquapool_errors_total{code=\"" + std::string(protocol::error_code_name(code)) + "\"}", count,
                        "errors sent, by code"));
  }
  for (const auto& [limit, count] : limit_breaches) {
    s.push_back(counter("aquapool_limit_breaches_total{limit=\"" + limit + "\"}", count, "limit breaches, by limit"));
  }
  return s;
}

std::string Metrics::summary() const {
  std::string line;
  for (const auto& sample : samples()) {
    if (!line.empty()) line += ' ';
    std::string name = sample.name.substr(sizeof("aquapool_") - 1);
    if (const auto total = name.find("_total"); total != std::string::npos) name.erase(total, sizeof("_total") - 1);
    line += fmt::format("{}={}", name, sample.value);
  }
  return line;
}

}  // namespace aquapool::server
