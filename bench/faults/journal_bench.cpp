#include "bench/faults/journal_bench.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/server_under_test.hpp"
#include "bench/harness/stats.hpp"
#include "client/client.hpp"
#include "pools/elements.hpp"

namespace aquapool::bench::faults {

using harness::Series;
using harness::Report;
using harness::ServerSpec;
using harness::ServerUnderTest;
using harness::Table;
using harness::fixed;
using harness::percentile_sorted;
using harness::summarize;
using harness::text;

namespace {

using Clock = std::chrono::steady_clock;

client::ClientOptions writer_options(std::uint16_t port) {
  client::ClientOptions o;
  o.port = port;
  o.client_name = "journal-bench";
  o.role = "writer";
  o.clock_sync = false;
  o.request_timeout = std::chrono::seconds(10);
  return o;
}

double stat(client::Client& client, const std::string& name) {
  for (const auto& e : client.stats()) {
    if (e.name == name) return e.value;
  }
  return 0;
}

// Counters and byte gauges are whole numbers, exact in a double up to 2^53.
std::uint64_t count(client::Client& client, const std::string& name) {
  return static_cast<std::uint64_t>(stat(client, name));
}

ServerSpec journaled_server(const std::string& policy, const std::string& dir) {
  ServerSpec spec;
  // No compaction during the measurement: its cost is a separate question.
  if (policy != "none") {
    spec.extra_args = {"--journal-dir", dir, "--fsync", policy, "--journal-compact-bytes",
                       std::to_string(std::uint64_t{1} << 40)};
  }
  return spec;
}

struct RestoreResult {
  double journal_mib = 0;
  double restore_ms = 0;     // as the server measured it
  double time_to_port_ms = 0;  // process start to listening, as the bench saw it
};

RestoreResult measure_restore(std::uint32_t commits, const JournalBenchOptions& options) {
  const std::string dir = (options.work_dir / "restore").string();
  std::filesystem::remove_all(dir);
  {
    ServerUnderTest server(journaled_server("never", dir));
    client::Client writer(writer_options(server.port()));
    const auto pool = writer.allocate("journal-bench", protocol::PoolKind::Data, 16, options.floats * 4);
    std::vector<float> values(options.floats);
    for (std::uint32_t i = 0; i < commits; ++i) {
      values[0] = static_cast<float>(i);
      writer.write_element(pool, i % 16, pools::encode_floats(values));
    }
  }
  RestoreResult result;
  result.journal_mib =
      static_cast<double>(std::filesystem::file_size(dir + "/journal.aqpj")) / (1024.0 * 1024.0);
  const auto start = Clock::now();
  ServerUnderTest server(journaled_server("never", dir));
  result.time_to_port_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  client::Client reader(writer_options(server.port()));
  result.restore_ms = stat(reader, "aquapool_restore_seconds") * 1e3;
  if (count(reader, "aquapool_restored_commits") != commits) {
    throw std::runtime_error("restore replayed " + std::to_string(count(reader, "aquapool_restored_commits")) +
                             " commits, not " + std::to_string(commits));
  }
  return result;
}

}  // namespace

PolicyResult measure_fsync_policy(const std::string& policy, const JournalBenchOptions& options) {
  const std::string dir = (options.work_dir / policy).string();
  std::filesystem::remove_all(dir);
  ServerUnderTest server(journaled_server(policy, dir));
  client::Client writer(writer_options(server.port()));
  const auto pool = writer.allocate("journal-bench", protocol::PoolKind::Data, 1, options.floats * 4);
  std::vector<float> values(options.floats);
  PolicyResult result;
  result.latency_us.reserve(options.commits);
  for (std::uint32_t i = 0; i < options.warmup_commits; ++i) writer.write_element(pool, 0, pools::encode_floats(values));
  const auto fsyncs_before = count(writer, "aquapool_journal_fsyncs_total");
  const auto start = Clock::now();
  for (std::uint32_t i = 0; i < options.commits; ++i) {
    values[0] = static_cast<float>(i);
    const auto before = Clock::now();
    writer.write_element(pool, 0, pools::encode_floats(values));
    result.latency_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - before).count());
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  result.commits_per_second = seconds > 0 ? options.commits / seconds : 0;
  result.fsyncs = count(writer, "aquapool_journal_fsyncs_total") - fsyncs_before;
  result.journal_bytes = count(writer, "aquapool_journal_size_bytes");
  std::filesystem::remove_all(dir);
  return result;
}

int run_journal_bench(const JournalBenchOptions& options) {
  Report report(options.out_dir, std::cout);
  std::filesystem::create_directories(options.work_dir);

  Table latency({"fsync", "commits", "bytes_per_commit", "p50_us", "p99_us", "max_us", "commits_per_s",
                 "ratio_p50_vs_none", "fsyncs", "journal_bytes"});
  std::vector<Series> cdf;
  double none_p50 = 0;
  for (const auto& policy : options.policies) {
    std::cerr << "journal: " << options.commits << " commits with fsync " << policy << " ...\n";
    const auto r = measure_fsync_policy(policy, options);
    const auto s = summarize(r.latency_us);
    if (policy == "none") none_p50 = s.p50;
    latency.add_row({policy, std::to_string(s.count), std::to_string(options.floats * 4), fixed(s.p50, 1),
                     fixed(s.p99, 1), fixed(s.max, 1), fixed(r.commits_per_second, 0),
                     none_p50 > 0 ? fixed(s.p50 / none_p50, 2) : "-", std::to_string(r.fsyncs),
                     std::to_string(r.journal_bytes)});
    auto sorted = r.latency_us;
    std::sort(sorted.begin(), sorted.end());
    Series series{policy, {}, {}};
    for (int p = 1; p <= 99; ++p) {
      series.x.push_back(p);
      series.y.push_back(percentile_sorted(sorted, p));
    }
    cdf.push_back(std::move(series));
  }
  report.table("commit latency of one synchronous writer per --fsync policy (none: no journal)", latency,
               "journal.csv");
  report.plot("journal.png",
              {"Commit latency per fsync policy (one writer, " + std::to_string(options.floats * 4) + " B commits)",
               "percentile", "latency (us)", false, true},
              cdf);

  Table restore({"commits", "journal_mib", "restore_ms", "time_to_listen_ms", "ms_per_10k_commits"});
  Series restore_series{"restore, as the server timed it", {}, {}};
  for (const auto commits : options.restore_commits) {
    std::cerr << "journal: restore of " << commits << " commits ...\n";
    const auto r = measure_restore(commits, options);
    restore.add_row({std::to_string(commits), fixed(r.journal_mib, 1), fixed(r.restore_ms, 1),
                     fixed(r.time_to_port_ms, 1), fixed(r.restore_ms * 10000.0 / commits, 2)});
    restore_series.x.push_back(r.journal_mib);
    restore_series.y.push_back(r.restore_ms);
  }
  std::filesystem::remove_all(options.work_dir / "restore");
  report.table(text("restore time at start for journals of growing size (", options.floats * 4, " B commits)"),
               restore, "journal_restore.csv");
  report.plot("journal_restore.png", {"Restore time vs journal size", "journal (MiB)", "restore (ms)", false, false},
              {restore_series});
  report.print_written();

  return 0;
}

harness::Command add_journal_command(CLI::App& app) {
  const auto options = std::make_shared<JournalBenchOptions>();
  auto* command = app.add_subcommand("journal", "commit latency per --fsync policy, restore time per journal size");
  command->add_option("--policies", options->policies, "none, never, everysec, always")
      ->check(CLI::IsMember({"none", "never", "everysec", "always"}))
      ->capture_default_str();
  command->add_option("--commits", options->commits, "measured commits per policy")->check(CLI::Range(1u, 10000000u))
      ->capture_default_str();
  command->add_option("--floats", options->floats, "floats per commit")->check(CLI::Range(1u, 65536u))
      ->capture_default_str();
  command->add_option("--restore-commits", options->restore_commits, "journal sizes to restore, in commits")
      ->capture_default_str();
  command->add_option("--work-dir", options->work_dir, "where the journals go (a real disk, not tmpfs)")
      ->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where tables, CSV and plots go");
  return {command, [options] { return run_journal_bench(*options); }};
}

}  // namespace aquapool::bench::faults
