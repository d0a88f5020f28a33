#pragma once
// What durability costs: commit latency and throughput of one writer against a real
// aquapoold per --fsync policy (and without a journal, the baseline), and how long a
// restart takes to restore journals of growing size. Journals go under work_dir,
// which must be on the disk being measured (a tmpfs makes every fsync free).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/harness/command.hpp"

namespace aquapool::bench::faults {

struct JournalBenchOptions {
  std::vector<std::string> policies{"none", "never", "everysec", "always"};
  std::uint32_t commits = 2000;  // measured per policy, after warm-up
  std::uint32_t warmup_commits = 100;
  std::uint32_t floats = 256;    // per commit: 1 KiB
  std::vector<std::uint32_t> restore_commits{10000, 40000, 100000};
  std::filesystem::path work_dir = "out/bench/journal-work";
  std::filesystem::path out_dir = "out/bench";
};

// One policy's commit latency ("none": no journal): `commits` synchronous writes of
// `floats` floats after the warm-up, against a fresh aquapoold journaling under work_dir.
struct PolicyResult {
  std::vector<double> latency_us;
  double commits_per_second = 0;
  std::uint64_t fsyncs = 0;
  std::uint64_t journal_bytes = 0;
};
PolicyResult measure_fsync_policy(const std::string& policy, const JournalBenchOptions& options);

// Runs both measurements, prints the tables, writes journal.csv, journal_restore.csv
// and their plots; returns 0.
int run_journal_bench(const JournalBenchOptions& options);

// `aquapool-bench journal`: adds the subcommand and its options to `app`.
harness::Command add_journal_command(CLI::App& app);

}  // namespace aquapool::bench::faults
