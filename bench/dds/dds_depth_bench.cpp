#include "bench/dds/dds_depth_bench.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/dds_domain.hpp"
#include "bench/harness/forked_members.hpp"
#include "bench/harness/load_average.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/stats.hpp"
#include "client/client.hpp"
#include "protocol/steady_clock.hpp"

namespace aquapool::bench::dds {

using harness::Report;
using harness::Series;
using harness::Table;
using harness::bench_dds_domain;
using harness::dds_transport_built;
using harness::fixed;
using harness::load_average;
using harness::run_forked_members;
using harness::summarize;

namespace {

constexpr std::uint32_t kFloatsPerElement = 4;
constexpr auto kMeetTimeout = std::chrono::seconds(30);
constexpr auto kCatchUpLimit = std::chrono::seconds(60);
constexpr auto kRunLimit = std::chrono::seconds(180);

struct Run {
  std::uint32_t domain = 0;
  std::uint32_t depth = 0;
  std::uint32_t commits = 0;
  std::uint32_t elements = 0;
  std::chrono::microseconds subscriber_work{0};
  std::string pool;
};

client::ClientOptions member_options(const Run& run, const std::string& name, const std::string& role) {
  client::ClientOptions o;
  o.transport = "dds";
  o.dds_domain = run.domain;
  o.dds_history_depth = run.depth;
  o.client_name = name;
  o.role = role;
  o.clock_sync = false;  // nothing here reads the clock; its pings would only add traffic
  o.request_timeout = std::chrono::milliseconds(10000);
  return o;
}

// Member 0: commits 1..N back to back, every float of every element = the commit's
// number. Returns {commits/s, write p50 µs, write p99 µs, steady ns of the last ack}.
std::vector<double> writer_member(const Run& run) {
  client::Client writer(member_options(run, "ddsdepth-writer", "writer"));
  const auto pool = writer.allocate(run.pool, protocol::PoolKind::Data, run.elements, kFloatsPerElement * 4);
  writer.barrier(run.pool, 0, 0, 2, kMeetTimeout);  // the subscriber holds its replica
  std::vector<float> floats(std::size_t{run.elements} * kFloatsPerElement);
  std::vector<double> write_us;
  const auto start = protocol::steady_now_ns();
  for (std::uint32_t k = 1; k <= run.commits; ++k) {
    std::fill(floats.begin(), floats.end(), static_cast<float>(k));
    protocol::Bytes bytes(floats.size() * sizeof(float));
    std::memcpy(bytes.data(), floats.data(), bytes.size());
    std::vector<protocol::ElementRange> ranges;
    ranges.push_back({0, run.elements, std::move(bytes)});
    const auto before = protocol::steady_now_ns();
    writer.write(pool, std::move(ranges));
    write_us.push_back(static_cast<double>(protocol::steady_now_ns() - before) / 1e3);
  }
  const auto end = protocol::steady_now_ns();
  writer.barrier(run.pool, 1, 0, 2, kCatchUpLimit + kMeetTimeout);  // keep the pool alive until it caught up
  const auto s = summarize(write_us);
  return {static_cast<double>(run.commits) / (static_cast<double>(end - start) / 1e9), s.p50, s.p99,
          static_cast<double>(end)};
}

// Whether every float of the pool holds `value`: the whole of one commit.
bool every_float_is(const pools::Pool& state, float value) {
  const auto bytes = state.data();
  for (std::size_t at = 0; at + sizeof(float) <= bytes.size(); at += sizeof(float)) {
    float held = 0;
    std::memcpy(&held, bytes.data() + at, sizeof(float));
    if (held != value) return false;
  }
  return true;
}

// Member 1: a replica of the pool. Returns {re-reads, versions seen, half commits,
// versions back, first version, steady ns when it held commit N}.
std::vector<double> subscriber_member(const Run& run) {
  client::Client subscriber(member_options(run, "ddsdepth-subscriber", "node"));
  const auto pool = subscriber.attach(run.pool);
  // Written on the transport's event thread, read here.
  std::atomic<std::uint64_t> newest{0}, snapshots{0}, seen{0}, half{0}, back{0}, first{0};
  std::atomic<std::int64_t> reached_ns{0};
  subscriber.subscribe(pool, [&](const pools::Pool& state, const protocol::Update& update) {
    const auto version = state.version();
    if (update.commits == 0) ++snapshots;
    if (seen++ == 0) first = version;
    if (version < newest) ++back;
    if (!every_float_is(state, static_cast<float>(version))) ++half;
    newest = std::max<std::uint64_t>(newest.load(), version);
    if (version >= run.commits && reached_ns == 0) reached_ns = protocol::steady_now_ns();
    std::this_thread::sleep_for(run.subscriber_work);
  });
  subscriber.barrier(run.pool, 0, 0, 2, kMeetTimeout);
  const auto deadline = std::chrono::steady_clock::now() + kCatchUpLimit;
  while (reached_ns == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  subscriber.barrier(run.pool, 1, 0, 2, kMeetTimeout);
  if (reached_ns == 0) {
    throw std::runtime_error("the subscriber held version " + std::to_string(newest) + " of " +
                             std::to_string(run.commits) + " after " + std::to_string(kCatchUpLimit.count()) + " s");
  }
  return {static_cast<double>(snapshots - 1), static_cast<double>(seen.load()), static_cast<double>(half.load()),
          static_cast<double>(back.load()), static_cast<double>(first.load()), static_cast<double>(reached_ns.load())};
}

}  // namespace

int run_dds_depth_bench(const DdsDepthOptions& options) {
  if (!dds_transport_built("ddsdepth")) return 1;
  Report report(options.out_dir, std::cout);
  const auto domain = bench_dds_domain();
  std::cout << "DDS history depth: an unpaced writer process, " << options.commits << " commits of "
            << options.elements << " elements (" << options.elements * kFloatsPerElement * 4
            << " bytes) each, one subscriber process spending " << options.subscriber_work_us
            << " µs on each update; loopback, domain " << domain << "; load at start "
            << load_average() << "\n";

  Table runs({"depth", "repeat", "commits", "commits_per_s", "write_p50_us", "write_p99_us", "re_reads",
              "skipped_commits", "half_commits", "versions_back", "lag_ms", "load_1min"});
  Table medians({"depth", "runs", "commits_per_s", "re_reads", "skipped_commits", "lag_ms"});
  Series re_reads{"re-reads (median of the runs)", {}, {}}, lag{"lag (median of the runs)", {}, {}};
  bool wrong = false;
  for (const auto depth : options.depths) {
    std::vector<double> rates, rereads, skips, lags;
    for (std::uint32_t repeat = 1; repeat <= options.repeats; ++repeat) {
      const Run run{domain, depth, options.commits, options.elements,
                    std::chrono::microseconds(options.subscriber_work_us),
                    "ddsdepth-" + std::to_string(getpid()) + "-" + std::to_string(depth) + "-" + std::to_string(repeat)};
      const auto results = run_forked_members(
          2, [&](std::uint32_t index) { return index == 0 ? writer_member(run) : subscriber_member(run); }, kRunLimit,
          "ddsdepth member");
      const auto& w = results.at(0);
      const auto& s = results.at(1);
      if (w.size() != 4 || s.size() != 6) throw std::runtime_error("a ddsdepth member returned a short result");
      // Versions first..N that the subscriber never held (each re-read jumps over some).
      const double skip = static_cast<double>(options.commits) - s[4] + 1 - s[1];
      const double lag_ms = (s[5] - w[3]) / 1e6;
      wrong = wrong || s[2] > 0 || s[3] > 0;
      runs.add_row({std::to_string(depth), std::to_string(repeat), std::to_string(options.commits), fixed(w[0], 0),
                    fixed(w[1], 1), fixed(w[2], 1), fixed(s[0], 0), fixed(skip, 0), fixed(s[2], 0), fixed(s[3], 0),
                    fixed(lag_ms, 1), load_average()});
      rates.push_back(w[0]);
      rereads.push_back(s[0]);
      skips.push_back(skip);
      lags.push_back(lag_ms);
    }
    const auto median = [](const std::vector<double>& v) { return summarize(v).p50; };
    medians.add_row({std::to_string(depth), std::to_string(options.repeats), fixed(median(rates), 0),
                     fixed(median(rereads), 1), fixed(median(skips), 0), fixed(median(lags), 1)});
    re_reads.x.push_back(depth);
    re_reads.y.push_back(median(rereads));
    lag.x.push_back(depth);
    lag.y.push_back(std::max(median(lags), 0.1));  // a log axis; the table has the value
  }
  report.table("every run (lag: from the writer's last ack to the subscriber holding that commit)", runs,
               "ddsdepth-runs.csv");
  report.table("medians per depth", medians, "ddsdepth.csv");
  // What depth buys (fewer re-reads of the pool) and how far behind the writer the
  // subscriber ends either way: two plots, two units.
  report.plot("ddsdepth-rereads.png",
              {"DDS history depth: how often a slow subscriber reads the pool afresh", "dds_history_depth",
               "re-reads in a run of " + std::to_string(options.commits) + " commits", true, false},
              {re_reads});
  report.plot("ddsdepth-lag.png",
              {"DDS history depth: how far behind a slow subscriber ends", "dds_history_depth",
               "lag behind the writer's last commit (ms)", true, true},
              {lag});
  report.print_written();

  if (wrong) {
    std::cerr << "ddsdepth: a subscriber saw half a commit or a version go back\n";
    return 1;
  }
  return 0;
}

harness::Command add_ddsdepth_command(CLI::App& app) {
  const auto options = std::make_shared<DdsDepthOptions>();
  auto* command = app.add_subcommand("ddsdepth", "DDS history depth: an unpaced writer against a subscriber's re-reads");
  command->add_option("--depths", options->depths, "dds_history_depth values")->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  command->add_option("--commits", options->commits, "commits per run")->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  command->add_option("--elements", options->elements, "elements per commit (4 floats each)")
      ->check(CLI::Range(1u, 4096u))->capture_default_str();
  command->add_option("--subscriber-work-us", options->subscriber_work_us, "the subscriber's time per update")
      ->check(CLI::Range(0u, 1000000u))->capture_default_str();
  command->add_option("--repeats", options->repeats, "runs per depth")->check(CLI::Range(1u, 100u))
      ->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where the CSV and plot go");
  return {command, [options] { return run_dds_depth_bench(*options); }};
}

}  // namespace aquapool::bench::dds
