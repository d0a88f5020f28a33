#include "bench/latency/fanout_bench.hpp"

#include <atomic>
#include <limits>
#include <chrono>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/process_cpu.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/server_under_test.hpp"
#include "bench/harness/stats.hpp"
#include "bench/harness/table.hpp"
#include "bench/latency/pingpong.hpp"
#include "bench/latency/wake_floor.hpp"
#include "client/client.hpp"
#include "client/transport_cli.hpp"
#include "pools/elements.hpp"
#include "protocol/steady_clock.hpp"

namespace aquapool::bench::latency {

using harness::Report;
using harness::ServerSpec;
using harness::ServerUnderTest;
using harness::Summary;
using harness::Table;
using harness::fixed;
using harness::summarize;
using harness::text;


namespace {

using Clock = std::chrono::steady_clock;

// Latencies one subscriber saw, filled on its event thread and read after the run.
struct SubscriberLog {
  std::mutex mutex;
  std::vector<double> latency_us;
  std::uint64_t coalesced = 0;
  std::uint64_t last_version = 0;
};

struct ConfigResult {
  Summary latency;
  std::uint64_t commits = 0;
  std::uint64_t coalesced = 0;
  double server_cpu_percent = 0;
  double bench_cpu_us_per_commit = 0;  // this process: the writer and every subscriber client
  bool all_final = true;
};

client::ClientOptions client_options(const FanoutOptions& options, const std::optional<ServerUnderTest>& server,
                                     const std::string& name, const std::string& role) {
  client::ClientOptions o = client::client_options(options.transport);
  if (server) o.port = server->port();
  o.client_name = name;
  o.role = role;
  o.request_timeout = std::chrono::seconds(5);
  return o;
}

ConfigResult run_config(std::uint32_t subscriber_count, std::uint32_t floats, const FanoutOptions& options) {
  std::optional<ServerUnderTest> server;
  if (options.transport.transport != "dds") server.emplace(ServerSpec{});
  client::Client writer(client_options(options, server, "fanout-writer", "writer"));
  // With more than one element each commit writes one of them, in turn: the sparse
  // commit of a big pool, where a subscriber's replica copies only what changed.
  const std::uint32_t elements = options.elements;
  const std::uint32_t element_floats = floats / elements;
  const auto pool = writer.allocate("fanout", protocol::PoolKind::Data, elements, element_floats * 4);

  std::vector<std::unique_ptr<SubscriberLog>> logs;
  std::vector<std::unique_ptr<client::Client>> subscribers;
  std::atomic<std::uint64_t> measure_from{std::numeric_limits<std::uint64_t>::max()};  // set after warm-up
  for (std::uint32_t i = 0; i < subscriber_count; ++i) {
    logs.push_back(std::make_unique<SubscriberLog>());
    auto& log = *logs.back();
    subscribers.push_back(
        std::make_unique<client::Client>(client_options(options, server, "fanout-sub-" + std::to_string(i), "node")));
    subscribers.back()->subscribe(subscribers.back()->attach("fanout"), [&log, &measure_from](const pools::Pool&, const protocol::Update& update) {
      const double latency = static_cast<double>(protocol::steady_now_ns() - update.commit_time_ns) / 1000.0;
      std::lock_guard lock(log.mutex);
      log.last_version = update.version;
      if (update.commits == 0 || update.version < measure_from.load()) return;
      log.latency_us.push_back(latency);
      if (update.commits > 1) log.coalesced += 1;
    });
  }

  std::vector<float> values(element_floats);
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options.rate_hz));
  const auto total = options.warmup_commits + static_cast<std::uint64_t>(options.seconds * options.rate_hz);
  auto next = Clock::now();
  double cpu_before = 0;
  double bench_cpu_before_ms = 0;
  auto wall_before = Clock::now();
  std::uint64_t last_version = 0;
  for (std::uint64_t i = 0; i < total; ++i) {
    std::this_thread::sleep_until(next);
    next += period;
    for (auto& v : values) v = static_cast<float>(i);
    const auto ack =
        writer.write_element(pool, static_cast<std::uint32_t>(i % elements), pools::encode_floats(values));
    last_version = ack.version;
    if (i + 1 == options.warmup_commits) {
      measure_from = ack.version + 1;
      cpu_before = server ? server->cpu_seconds() : 0;
      bench_cpu_before_ms = harness::process_cpu_ms();
      wall_before = Clock::now();
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - wall_before).count();
  const double cpu = server ? server->cpu_seconds() - cpu_before : 0;
  const double bench_cpu_ms = harness::process_cpu_ms() - bench_cpu_before_ms;

  // Let the last updates arrive (bounded), then collect.
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  ConfigResult result;
  for (auto& log : logs) {
    while (Clock::now() < deadline) {
      {
        std::lock_guard lock(log->mutex);
        if (log->last_version >= last_version) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  std::vector<double> all;
  for (auto& log : logs) {
    std::lock_guard lock(log->mutex);
    all.insert(all.end(), log->latency_us.begin(), log->latency_us.end());
    result.coalesced += log->coalesced;
    result.all_final = result.all_final && log->last_version >= last_version;
  }
  subscribers.clear();
  result.latency = summarize(std::move(all));
  result.commits = total - options.warmup_commits;
  result.server_cpu_percent = server && wall > 0 ? 100.0 * cpu / wall : -1;
  result.bench_cpu_us_per_commit = result.commits > 0 ? bench_cpu_ms * 1000.0 / static_cast<double>(result.commits) : 0;
  return result;
}

}  // namespace

int run_fanout_bench(const FanoutOptions& options) {
  Report report(options.out_dir, std::cout);

  // Two floors: back to back (the CPUs stay awake) and paced like the commits (every
  // hop may wake an idle CPU, as aquapool's hops do at 60 Hz).
  const auto rtt = summarize(raw_tcp_pingpong(5000, 64, 0));
  const auto paced = summarize(raw_tcp_pingpong(240, 64, options.rate_hz));
  std::cout << "raw loopback TCP ping-pong, 64 B: back to back RTT p50 " << fixed(rtt.p50, 1) << " us, p99 "
            << fixed(rtt.p99, 1) << " us; at " << options.rate_hz << " Hz RTT p50 " << fixed(paced.p50, 1)
            << " us, p99 " << fixed(paced.p99, 1) << " us (one-way floor = RTT/2)\n";
  // Where a woken thread runs decides whether the hops after a commit overlap (the ack
  // waking the writer, the update waking a subscriber) or take turns on one CPU.
  const auto wake_summary = [&options](WakeCpu where) -> std::optional<Summary> {
    auto samples = wake_latency_us(where, 240, options.rate_hz);
    if (!samples) return std::nullopt;
    return summarize(std::move(*samples));
  };
  const auto same_cpu = wake_summary(WakeCpu::Same);
  const auto other_cpu = wake_summary(WakeCpu::Other);
  const auto wake_p50 = [](const std::optional<Summary>& wake) {
    return wake ? fixed(wake->p50, 1) + " us" : std::string("(cannot pin)");
  };
  std::cout << "a wake-up while the waker keeps running: on its CPU p50 " << wake_p50(same_cpu)
            << ", on another CPU p50 " << wake_p50(other_cpu)
            << " (where the second is much the larger, the kernel keeps woken threads on the waker's CPU)\n\n";

  Table table({"subscribers", "floats", "elements", "commits", "samples", "p50_us", "p99_us", "max_us",
               "server_cpu_%", "bench_cpu_us_per_commit", "coalesced", "all_final"});
  table.add_row({"raw-pingpong/2", "16", "1", "5000", std::to_string(rtt.count), fixed(rtt.p50 / 2, 1),
                 fixed(rtt.p99 / 2, 1), fixed(rtt.max / 2, 1), "-", "-", "-", "-"});
  table.add_row({"raw-paced/2", "16", "1", std::to_string(paced.count), std::to_string(paced.count),
                 fixed(paced.p50 / 2, 1), fixed(paced.p99 / 2, 1), fixed(paced.max / 2, 1), "-", "-", "-", "-"});
  const auto add_wake_row = [&table](const std::string& name, const std::optional<Summary>& wake) {
    if (!wake) return;
    table.add_row({name, "-", "-", std::to_string(wake->count), std::to_string(wake->count), fixed(wake->p50, 1),
                   fixed(wake->p99, 1), fixed(wake->max, 1), "-", "-", "-", "-"});
  };
  add_wake_row("wake-same-cpu", same_cpu);
  add_wake_row("wake-other-cpu", other_cpu);
  for (auto floats : options.floats) {
    for (auto subscribers : options.subscribers) {
      std::cerr << "fanout: " << subscribers << " subscribers x " << floats << " floats at " << options.rate_hz
                << " Hz ...\n";
      const auto r = run_config(subscribers, floats, options);
      table.add_row({std::to_string(subscribers), std::to_string(floats), std::to_string(options.elements),
                     std::to_string(r.commits), std::to_string(r.latency.count), fixed(r.latency.p50, 1),
                     fixed(r.latency.p99, 1), fixed(r.latency.max, 1),
                     r.server_cpu_percent < 0 ? "-" : fixed(r.server_cpu_percent, 1),
                     fixed(r.bench_cpu_us_per_commit, 1), std::to_string(r.coalesced), r.all_final ? "yes" : "NO"});
    }
  }
  report.table(text("fan-out latency over ", options.transport.transport, ", commit stamp to subscriber callback, ",
                    options.rate_hz, " Hz, ", options.seconds, " s per row"),
               table, "fanout.csv");
  report.print_written();

  return 0;
}

harness::Command add_fanout_command(CLI::App& app) {
  const auto options = std::make_shared<FanoutOptions>();
  auto* command = app.add_subcommand("fanout", "commit-to-callback latency for 1..30 subscribers");
  command->add_option("--subscribers", options->subscribers, "subscriber counts")
      ->capture_default_str()
      ->check(CLI::Range(1u, 256u));
  command->add_option("--floats", options->floats, "floats in the pool")
      ->capture_default_str()
      ->check(CLI::Range(1u, 1u << 22));
  command->add_option("--elements", options->elements,
                      "elements the pool's floats are split into; each commit writes one of them, in turn")
      ->capture_default_str()
      ->check(CLI::Range(1u, 1u << 20));
  command->add_option("--rate", options->rate_hz, "commits per second")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10000.0));
  harness::add_seconds_option(*command, options->seconds, "measured seconds per configuration");
  harness::add_out_option(*command, options->out_dir, "where the CSV goes");
  client::add_transport_choice(*command, options->transport);
  return {command, [options] {
            for (const auto floats : options->floats) {
              if (floats % options->elements != 0) {
                throw CLI::ValidationError("--elements", std::to_string(floats) + " floats do not split into " +
                                                             std::to_string(options->elements) + " equal elements");
              }
            }
            return run_fanout_bench(*options);
          }};
}

}  // namespace aquapool::bench::latency
