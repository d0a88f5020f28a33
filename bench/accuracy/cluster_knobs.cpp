#include "bench/accuracy/cluster_knobs.hpp"

#include <chrono>
#include <fstream>
#include <limits>
#include <string>

#include "bench/coherence/run.hpp"
#include "bench/faults/journal_bench.hpp"
#include "bench/harness/stats.hpp"
#include "bench/harness/table.hpp"
#include "node/render_node.hpp"
#include "server/server_context.hpp"

namespace aquapool::bench::accuracy {

namespace {

constexpr double kTestBRateHz = 30;

// A centisecond count from /proc, or `fallback` when the file is missing or unreadable.
double centiseconds(const std::filesystem::path& file, double fallback) {
  std::ifstream in(file);
  double value = 0;
  return in >> value && value >= 0 ? value : fallback;
}

}  // namespace

double kernel_writeback_bound_seconds(const std::filesystem::path& proc_vm) {
  return (centiseconds(proc_vm / "dirty_expire_centisecs", 3000) +
          centiseconds(proc_vm / "dirty_writeback_centisecs", 500)) / 100;
}

std::vector<AccuracyRow> sync_mode_rows(const SyncKnobOptions& o) {
  const node::SyncMode node_default = node::NodeOptions{}.sync;  // what aquapool-node runs unless told (--sync)
  const std::string reference =
      "the AQUA paper's Test B (aquapoold, animator and 2 render nodes on this host, one fan at " +
      harness::fixed(kTestBRateHz, 0) + " Hz, 800x600, 60 fps), " + std::to_string(o.grabs) +
      " grabs at 20 Hz (error: % of grabs where the displays differ); time: commit to present of the grabbed "
      "frames, median";
  std::vector<AccuracyRow> rows;
  for (auto mode : {node::SyncMode::Free, node::SyncMode::Locked, node::SyncMode::Barrier}) {
    coherence::RunSpec spec;
    spec.mode = mode;
    spec.update_hz = kTestBRateHz;
    spec.grabs = o.grabs;
    spec.scene = o.scene;
    spec.work_dir = o.work_dir / std::string(node::sync_mode_name(mode));
    const coherence::RunResult r = coherence::run_coherence(spec);
    const double out_of_sync = r.grabs == 0 ? 0 : 100.0 * r.out_of_sync / r.grabs;
    rows.push_back({"sync", "sync mode",
                    std::string(node::sync_mode_name(mode)) + (o.quick ? " (quick: " + std::to_string(r.grabs) +
                                                                             " grabs)" : ""),
                    r.commit_to_present_ms.p50, out_of_sync, "% grabs out of sync", reference, mode == node_default});
  }
  return rows;
}

std::vector<AccuracyRow> journal_rows(const JournalKnobOptions& o) {
  faults::JournalBenchOptions bench;
  bench.commits = o.commits;
  bench.warmup_commits = o.warmup_commits;
  bench.work_dir = o.work_dir;
  std::filesystem::create_directories(o.work_dir);
  const double never_seconds = kernel_writeback_bound_seconds();
  // What aquapoold runs unless told (--fsync, --fsync-interval-ms).
  const server::ServerOptions server_defaults;
  const std::string default_policy = server::fsync_policy_name(server_defaults.fsync);
  const double interval_seconds = std::chrono::duration<double>(server_defaults.fsync_interval).count();
  const std::string reference =
      "one synchronous writer of 1 KiB commits against aquapoold, " + std::to_string(o.commits) +
      " commits (error: the seconds of acknowledged commits a machine crash can lose: 0 for always, one " +
      harness::fixed(interval_seconds, 0) + " s interval for everysec, the kernel's write-back bound for never "
      "(vm.dirty_expire_centisecs plus one vm.dirty_writeback_centisecs period: " + harness::fixed(never_seconds, 0) +
      " s here), all of them without a journal, where a crash of aquapoold alone loses everything); time: commit "
      "latency, median";
  std::vector<AccuracyRow> rows;
  for (const std::string policy : {"none", "never", "everysec", "always"}) {
    const auto r = faults::measure_fsync_policy(policy, bench);
    const double at_risk = policy == "none"       ? std::numeric_limits<double>::infinity()
                           : policy == "always"   ? 0
                           : policy == "everysec" ? interval_seconds
                                                  : never_seconds;
    rows.push_back({"journal", "fsync policy",
                    policy + " (" + harness::fixed(r.commits_per_second, 0) + " commits/s" +
                        (policy == "none" ? ", no journal" : "") + ")",
                    harness::summarize(r.latency_us).p50 / 1000, at_risk, "s of commits a machine crash can lose",
                    reference, policy == default_policy});
  }
  std::filesystem::remove_all(o.work_dir);
  return rows;
}

}  // namespace aquapool::bench::accuracy
