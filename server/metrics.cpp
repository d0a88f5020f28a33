#include "server/metrics.hpp"

namespace aquapool::server {

std::string Metrics::summary() const {
  std::string line = "connections=" + std::to_string(connections_accepted) +
                     " refused=" + std::to_string(connections_refused) +
                     " auth_failures=" + std::to_string(auth_failures) + " commits=" + std::to_string(commits) +
                     " bytes_in=" + std::to_string(bytes_in) + " bytes_out=" + std::to_string(bytes_out) +
                     " updates_shared=" + std::to_string(updates_shared) +
                     " updates_coalesced=" + std::to_string(updates_coalesced) +
                     " commits_coalesced=" + std::to_string(commits_coalesced) +
                     " slow_disconnects=" + std::to_string(slow_disconnects) +
                     " resumes_changes=" + std::to_string(resumes_changes) +
                     " resumes_snapshot=" + std::to_string(resumes_snapshot) +
                     " barrier_releases=" + std::to_string(barrier_releases) +
                     " barrier_timeouts=" + std::to_string(barrier_timeouts) + " errors={";
  bool first = true;
  for (const auto& [code, count] : errors_sent) {
    line += (first ? "" : ",") + std::string(protocol::error_code_name(code)) + ":" + std::to_string(count);
    first = false;
  }
  return line + "}";
}

}  // namespace aquapool::server
