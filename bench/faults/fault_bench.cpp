#include "bench/faults/fault_bench.hpp"

#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>

#include "bench/faults/fault_run.hpp"
#include "bench/harness/common_options.hpp"
#include "bench/harness/remote_host.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/server_under_test.hpp"
#include "bench/harness/stats.hpp"

namespace aquapool::bench::faults {

using harness::RemoteHost;
using harness::Series;
using harness::Report;
using harness::ServerSpec;
using harness::ServerUnderTest;
using harness::Table;
using harness::fixed;
using harness::summarize;
using harness::text;

int run_fault_bench(const FaultBenchOptions& options) {
  Report report(options.out_dir, std::cout);
  std::optional<RemoteHost> remote;
  ServerSpec spec;
  std::string token;
  if (options.netns) {
    remote.emplace("aqp-faults-s", "10.204.0.1", "10.204.0.2");
    spec.netns = remote->netns();
    spec.listen = remote->remote_address();
    token = "aqp-faults-bench-token";  // a server off loopback needs one; this one never leaves the veth
    const auto token_file = options.out_dir / "token";
    std::ofstream(token_file) << token << "\n";
    spec.extra_args = {"--token-file", token_file.string()};
  }
  ServerUnderTest server(spec);
  Table summary({"scenario", "runs", "subscribers", "recovery_p50_ms", "recovery_max_ms", "within_1s_%", "acked",
                 "failed", "lost_acked", "went_back", "converged_runs", "reconnects", "relay_lost_chunks"});
  Table runs({"scenario", "run", "subscriber", "recovery_ms", "version_at_fault_end", "final_version"});
  std::vector<Series> series;
  bool all_good = true;
  std::uint32_t pool_number = 0;
  for (const auto& scenario : standard_fault_scenarios()) {
    std::vector<double> recoveries;
    std::uint64_t acked = 0, failed = 0, lost = 0, went_back = 0, reconnects = 0, lost_chunks = 0;
    std::uint32_t converged = 0, within = 0, total = 0;
    Series line{scenario.name, {}, {}};
    for (std::uint32_t run = 0; run < options.repeats; ++run) {
      std::cerr << "faults: " << scenario.name << ", run " << run + 1 << " of " << options.repeats << " ...\n";
      FaultRunOptions o;
      o.server_host = spec.listen;
      o.server_port = server.port();
      o.token = token;
      o.pool = "faults-" + std::to_string(pool_number++);
      o.subscribers = options.subscribers;
      o.write_hz = options.write_hz;
      o.seed = run + 1;
      const auto r = run_fault_scenario(o, scenario);
      for (std::size_t s = 0; s < r.recovery_ms.size(); ++s) {
        const double ms = r.recovery_ms[s];
        ++total;
        if (ms >= 0) recoveries.push_back(ms);
        if (ms >= 0 && ms <= 1000) ++within;
        runs.add_row({scenario.name, std::to_string(run + 1), std::to_string(s), ms < 0 ? "never" : fixed(ms, 1),
                      std::to_string(r.version_at_fault_end), std::to_string(r.final_version)});
      }
      line.x.push_back(run + 1);
      line.y.push_back(r.max_recovery_ms());
      acked += r.acked_writes;
      failed += r.failed_writes;
      lost += r.lost_acked_writes;
      went_back += r.versions_went_back;
      reconnects += r.reconnects;
      lost_chunks += r.relay.chunks_lost;
      converged += r.converged ? 1 : 0;
      all_good = all_good && r.converged && r.lost_acked_writes == 0 && r.versions_went_back == 0;
    }
    const auto stats = summarize(recoveries);
    summary.add_row({scenario.name, std::to_string(options.repeats), std::to_string(options.subscribers),
                     fixed(stats.p50, 1), fixed(stats.max, 1), fixed(total ? 100.0 * within / total : 0, 0),
                     std::to_string(acked), std::to_string(failed), std::to_string(lost), std::to_string(went_back),
                     std::to_string(converged), std::to_string(reconnects), std::to_string(lost_chunks)});
    series.push_back(std::move(line));
  }
  if (options.netns) std::cout << "server in network namespace " << spec.netns << " at " << spec.listen << "\n";
  report.table(text("network faults through aquapool-relay: writer at ", options.write_hz, " Hz and ",
                    options.subscribers, " subscribers behind the relay; recovery = fault end → every subscriber ",
                    "holds the server's version of that moment"),
               summary, "faults.csv");
  report.csv(runs, "faults-runs.csv");
  report.plot("faults-recovery.png",
              {"Recovery after each network fault (slowest of the subscribers)", "run", "recovery (ms)"}, series);
  report.print_written();

  return all_good ? 0 : 1;
}

harness::Command add_faults_command(CLI::App& app) {
  const auto options = std::make_shared<FaultBenchOptions>();
  auto* command = app.add_subcommand("faults", "recovery after network faults through aquapool-relay");
  command->add_option("--repeats", options->repeats, "runs per scenario")->check(CLI::Range(1u, 1000u))
      ->capture_default_str();
  command->add_option("--subscribers", options->subscribers, "subscribers behind the relay")
      ->check(CLI::Range(1u, 100u))->capture_default_str();
  command->add_option("--rate", options->write_hz, "writer commits per second")->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where tables, CSV and the plot go");
  command->add_flag("--netns", options->netns, "server in network namespace aqp-faults-s (10.204.0.1; needs root)");
  return {command, [options] { return run_fault_bench(*options); }};
}

}  // namespace aquapool::bench::faults
