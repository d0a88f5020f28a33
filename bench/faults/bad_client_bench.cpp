#include "bench/faults/bad_client_bench.hpp"

#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>

#include "bench/faults/bad_clients.hpp"
#include "bench/harness/common_options.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/server_under_test.hpp"
#include "bench/harness/stats.hpp"
#include "bench/harness/tcp_client_options.hpp"
#include "client/client.hpp"
#include "protocol/steady_clock.hpp"

namespace aquapool::bench::faults {

using harness::Report;
using harness::ServerSpec;
using harness::ServerUnderTest;
using harness::Summary;
using harness::Table;
using harness::fixed;
using harness::summarize;
using harness::text;
using harness::tcp_client_options;

namespace {

using Clock = std::chrono::steady_clock;

// A writer and a subscriber of one pool, connected before any attack starts (a
// flood at the connection limit would refuse them otherwise).
class GoodClients {
 public:
  GoodClients(std::uint16_t port, const std::string& pool_name)
      : writer_(tcp_client_options(port, "good-writer", "writer", std::chrono::seconds(5))),
        pool_(writer_.allocate(pool_name, protocol::PoolKind::Data, 16, 16)),
        subscriber_(tcp_client_options(port, "good-subscriber", "node", std::chrono::seconds(5))) {
    subscriber_.subscribe(subscriber_.attach(pool_name), [this](const pools::Pool& state, const protocol::Update& update) {
      if (update.commits == 0) return;  // the snapshot
      std::lock_guard lock(mutex_);
      latency_us_.push_back(static_cast<double>(protocol::steady_now_ns() - state.commit_time_ns()) / 1000.0);
    });
  }

  // Commit stamp → subscriber callback, in µs, for `seconds` of commits at `rate_hz`.
  Summary measure(const BadClientBenchOptions& options) {
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1 / options.rate_hz));
    const auto end = Clock::now() + std::chrono::duration<double>(options.seconds);
    std::vector<std::byte> bytes(16);
    for (auto next = Clock::now(); next < end; next += period) {
      std::this_thread::sleep_until(next);
      writer_.write_element(pool_, 3, bytes);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::lock_guard lock(mutex_);
    return summarize(latency_us_);
  }

 private:
  // Before the subscriber: its callback may still run while it is destroyed.
  std::mutex mutex_;
  std::vector<double> latency_us_;
  client::Client writer_;
  client::PoolHandle pool_;
  client::Client subscriber_;
};

}  // namespace

int run_bad_client_bench(const BadClientBenchOptions& options) {
  Report report(options.out_dir, std::cout);
  // Limits low enough that the flood and the silent handshakes reach them in seconds.
  ServerSpec spec;
  spec.extra_args = {"--max-connections", "64", "--handshake-timeout-ms", "1000"};
  ServerUnderTest server(spec);
  const std::vector<BadClientKind> every{BadClientKind::OversizedLength, BadClientKind::Garbage,
                                         BadClientKind::SilentHandshake, BadClientKind::ConnectionFlood};
  struct Condition {
    std::string name;
    std::vector<BadClientKind> kinds;
  };
  std::vector<Condition> conditions{{"baseline", {}}};
  for (const auto kind : every) conditions.push_back({bad_client_name(kind), {kind}});
  conditions.push_back({"all at once", every});

  Table table({"condition", "samples", "p50_us", "p99_us", "p99_vs_baseline", "bad_attempts", "closed_by_server",
               "slowest_close_ms", "refused", "unanswered"});
  double baseline_p99 = 0;
  int pool_number = 0;
  for (const auto& condition : conditions) {
    std::cerr << "badclients: " << condition.name << " ...\n";
    GoodClients good(server.port(), "good-" + std::to_string(pool_number++));
    std::optional<BadClients> bad;
    // The flood holds 80 connections against the limit of 64.
    if (!condition.kinds.empty()) {
      bad.emplace(server.port(), condition.kinds, 80);
      std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the attack ramp up
    }
    const auto latency = good.measure(options);
    std::uint64_t attempts = 0, closed = 0, slowest = 0, refused = 0, unanswered = 0;
    if (bad) {
      bad->stop();
      for (const auto kind : condition.kinds) {
        const auto& c = bad->counts(kind);
        attempts += c.attempts;
        closed += c.closed_by_server;
        slowest = std::max<std::uint64_t>(slowest, c.close_ms_max);
        refused += c.refused;
        unanswered += c.unanswered;
      }
    }
    if (condition.kinds.empty()) baseline_p99 = latency.p99;
    table.add_row({condition.name, std::to_string(latency.count), fixed(latency.p50, 1), fixed(latency.p99, 1),
                   baseline_p99 > 0 ? fixed(latency.p99 / baseline_p99, 2) : "-", std::to_string(attempts),
                   std::to_string(closed), std::to_string(slowest), std::to_string(refused),
                   std::to_string(unanswered)});
  }
  report.table(text("a well-behaved client's commit-to-callback latency at ", options.rate_hz,
                    " Hz while bad clients hammer the server (", options.seconds, " s per row)"),
               table, "badclients.csv");
  report.print_written();

  return 0;
}

harness::Command add_badclients_command(CLI::App& app) {
  const auto options = std::make_shared<BadClientBenchOptions>();
  auto* command = app.add_subcommand("badclients", "a good client's latency while bad clients hammer the server");
  harness::add_seconds_option(*command, options->seconds, "measured seconds per condition")
      ->check(CLI::Range(0.5, 3600.0));
  command->add_option("--rate", options->rate_hz, "good writer's commits per second")
      ->check(CLI::Range(1.0, 1000.0))->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where the CSV goes");
  return {command, [options] { return run_bad_client_bench(*options); }};
}

}  // namespace aquapool::bench::faults
