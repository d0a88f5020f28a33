#include "bench/dds/ddssync_bench.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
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
#include "bench/harness/server_under_test.hpp"
#include "bench/harness/stats.hpp"
#include "client/transport.hpp"
#include "protocol/steady_clock.hpp"

namespace aquapool::bench::dds {

using harness::Report;
using harness::Series;
using harness::ServerSpec;
using harness::ServerUnderTest;
using harness::Table;
using harness::bench_dds_domain;
using harness::dds_transport_built;
using harness::fixed;
using harness::load_average;
using harness::run_forked_members;
using harness::summarize;

namespace {

constexpr std::uint32_t kWarmupFrames = 20;
// A hang guard, far above any round seen: a member that never arrives fails the run.
constexpr auto kBarrierTimeout = std::chrono::seconds(10);
constexpr auto kRunLimit = std::chrono::seconds(300);

// Which transport a member process uses, how it reaches the others, and for the
// timeout sweep: its barrier timeout, and the frame at which member 0 dies (without a
// goodbye: _exit, as a crash) if it does.
struct Path {
  std::string transport;  // "dds", or "tcp" for the aquapoold baseline
  client::TransportOptions options;
  std::chrono::milliseconds barrier_timeout = kBarrierTimeout;
  std::optional<std::uint64_t> first_dies_at;
};

Path dds_path(std::uint32_t domain) {
  Path path;
  path.transport = "dds";
  path.options.dds_domain = domain;
  path.options.client_name = "ddssync-bench";
  path.options.request_timeout = std::chrono::milliseconds(2000);
  return path;
}

// What one member measures, written to its pipe as doubles.
using PathJob = std::vector<double> (*)(const Path& path, std::uint32_t index, std::uint32_t members,
                                        std::uint32_t count);

std::vector<double> barrier_member(const Path& path, std::uint32_t, std::uint32_t members, std::uint32_t frames) {
  auto transport = client::make_transport(path.transport, path.options);
  transport->connect();
  std::vector<double> rounds_ms;
  const std::string group = "ddssync-bench";
  for (std::uint64_t frame = 0; frame < kWarmupFrames + frames; ++frame) {
    const auto start = protocol::steady_now_ns();
    const auto release = transport->barrier({group, frame, frame, members}, kBarrierTimeout);
    if (!release || release->members < members) throw std::runtime_error("a barrier round lost a member");
    if (frame >= kWarmupFrames) rounds_ms.push_back(static_cast<double>(protocol::steady_now_ns() - start) / 1e6);
  }
  // Stay until every member is through its last round: leaving early would make the
  // others' last rounds wait for a member that is gone.
  transport->barrier({group, kWarmupFrames + frames, 0, members}, kBarrierTimeout);
  transport->close();
  return rounds_ms;
}

// Pairs of (round trip µs, |offset| µs) for the exchanges this member made against
// another participant; the reference member measures against itself and returns none.
// Pairs of (round ms, members counted) under `path.barrier_timeout`; member 0 may die.
std::vector<double> timeout_member(const Path& path, std::uint32_t index, std::uint32_t members,
                                   std::uint32_t frames) {
  auto transport = client::make_transport(path.transport, path.options);
  transport->connect();
  const std::string group = "ddssync-bench-timeout";
  // Everyone discovered before the timeout matters.
  transport->barrier({group, 0, 0, members}, kBarrierTimeout);
  std::vector<double> out;
  for (std::uint64_t frame = 1; frame <= kWarmupFrames + frames; ++frame) {
    if (index == 0 && path.first_dies_at && frame == *path.first_dies_at) _exit(0);
    const auto start = protocol::steady_now_ns();
    const auto release = transport->barrier({group, frame, frame, members}, path.barrier_timeout);
    if (!release) throw std::runtime_error("no release");
    if (frame > kWarmupFrames) {
      out.push_back(static_cast<double>(protocol::steady_now_ns() - start) / 1e6);
      out.push_back(release->members);
    }
    frame = std::max(frame, release->frame);
  }
  transport->close();
  return out;
}

std::vector<double> clock_member(const Path& path, std::uint32_t, std::uint32_t members, std::uint32_t pings) {
  auto transport = client::make_transport(path.transport, path.options);
  transport->connect();
  const std::string group = "ddssync-bench-clock";
  // Meet first, so that both have discovered each other and agree on the reference.
  transport->barrier({group, 0, 0, members}, kBarrierTimeout);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  std::vector<double> out;
  for (std::uint32_t i = 0; i < pings; ++i) {
    const auto sample = transport->clock_ping();
    if (sample.t1 == sample.t4) continue;  // this member is the reference
    out.push_back(static_cast<double>(sample.rtt_ns()) / 1e3);
    out.push_back(std::abs(static_cast<double>(sample.offset_ns())) / 1e3);
  }
  transport->barrier({group, 1, 0, members}, kBarrierTimeout);
  transport->close();
  return out;
}

// Forks `members` processes that each run `job` and send back its doubles; returns
// them concatenated. Throws if any member fails or the run exceeds its limit.
std::vector<double> run_members(PathJob job, const Path& path, std::uint32_t members, std::uint32_t count) {
  std::vector<double> values;
  const auto each = run_forked_members(
      members, [&](std::uint32_t index) { return job(path, index, members, count); }, kRunLimit, "ddssync member");
  for (const auto& member : each) values.insert(values.end(), member.begin(), member.end());
  return values;
}

}  // namespace

int run_ddssync_bench(const DdsSyncOptions& options) {
  if (!dds_transport_built("ddssync")) return 1;
  Report report(options.out_dir, std::cout);
  const auto domain = bench_dds_domain();
  std::cout << "DDS barrier and clock without a server, loopback, domain " << domain << "; load at start "
            << load_average() << "\n";

  Table barriers({"transport", "members", "rounds", "round_p50_ms", "round_p99_ms", "round_max_ms", "rounds_per_s_p50",
                  "samples_per_round", "load_1min"});
  std::vector<Series> series;
  const auto sweep = [&](const Path& path, const std::string& label, bool all_to_all) {
    Series p50{label + " p50", {}, {}}, p99{label + " p99", {}, {}};
    for (const auto members : options.members) {
      const auto s = summarize(run_members(barrier_member, path, members, options.frames));
      // Over DDS every member takes every member's arrival; aquapoold takes N and sends N.
      const auto samples = all_to_all ? members * members : 2 * members;
      barriers.add_row({label, std::to_string(members), std::to_string(s.count), fixed(s.p50, 3), fixed(s.p99, 3),
                        fixed(s.max, 3), fixed(s.p50 > 0 ? 1000.0 / s.p50 : 0.0, 0), std::to_string(samples),
                        load_average()});
      p50.x.push_back(members);
      p50.y.push_back(s.p50);
      p99.x.push_back(members);
      p99.y.push_back(s.p99);
    }
    series.push_back(p50);
    series.push_back(p99);
  };
  sweep(dds_path(domain), "dds", true);
  {
    // The same rounds through aquapoold's barrier, for scale.
    ServerUnderTest server(ServerSpec{});
    Path tcp;
    tcp.transport = "tcp";
    tcp.options.port = server.port();
    tcp.options.client_name = "ddssync-bench";
    sweep(tcp, "tcp (aquapoold)", false);
  }
  report.table("barrier round (arrival to release, members arriving back to back), every member's rounds", barriers,
               "ddssync-barrier.csv");
  report.plot("ddssync-barrier.png",
              {"Swap barrier round time: DDS without a server vs aquapoold over TCP (loopback)", "members",
               "round time (ms)"},
              series);

  // The barrier timeout is the knob: a short one costs a short stall when a member dies,
  // but releases rounds without a member that was only slow (they draw unsynchronised).
  Table sweep_table({"timeout_ms", "members", "rounds", "rounds_short_no_fault_%", "round_p50_ms",
                     "stall_at_kill_ms", "load_1min"});
  Series stall{"4 members, one killed", {}, {}}, short_rounds{"4 members, none killed", {}, {}};
  constexpr std::uint32_t kSweepMembers = 4;
  for (const auto timeout_ms : options.timeouts_ms) {
    auto path = dds_path(domain);
    path.barrier_timeout = std::chrono::milliseconds(timeout_ms);
    const auto healthy = run_members(timeout_member, path, kSweepMembers, options.frames);
    std::vector<double> rounds;
    std::size_t short_count = 0;
    for (std::size_t i = 0; i + 1 < healthy.size(); i += 2) {
      rounds.push_back(healthy[i]);
      if (healthy[i + 1] < kSweepMembers) ++short_count;
    }
    path.first_dies_at = kWarmupFrames + options.frames / 2;
    const auto killed = run_members(timeout_member, path, kSweepMembers, options.frames);
    double worst = 0;
    for (std::size_t i = 0; i < killed.size(); i += 2) worst = std::max(worst, killed[i]);
    const auto s = summarize(rounds);
    const double short_percent = rounds.empty() ? 0.0 : 100.0 * static_cast<double>(short_count) / static_cast<double>(rounds.size());
    sweep_table.add_row({std::to_string(timeout_ms), std::to_string(kSweepMembers), std::to_string(s.count),
                         fixed(short_percent, 2), fixed(s.p50, 3), fixed(worst, 1), load_average()});
    stall.x.push_back(timeout_ms);
    stall.y.push_back(worst);
    short_rounds.x.push_back(timeout_ms);
    short_rounds.y.push_back(short_percent);
  }
  report.table("barrier timeout over DDS, " + std::to_string(kSweepMembers) +
                   " members: rounds released without a member that was only slow (no fault), and the survivors' "
                   "longest round when one is killed",
               sweep_table, "ddssync-timeout.csv");
  report.plot("ddssync-timeout-stall.png",
              {"DDS barrier timeout: longest round of the survivors when a member is killed", "timeout (ms)",
               "stall (ms)", true, true},
              {stall});
  report.plot("ddssync-timeout-short.png",
              {"DDS barrier timeout: rounds released without a member that was only slow", "timeout (ms)",
               "rounds released short, no fault (%)", true, false},
              {short_rounds});

  Table clock({"transport", "pings", "rtt_p50_us", "rtt_p99_us", "offset_error_p50_us", "offset_error_p99_us",
               "offset_error_max_us", "load_1min"});
  const auto measure_clock = [&](const Path& path, const std::string& label) {
    const auto pairs = run_members(clock_member, path, 2, options.pings);
    std::vector<double> rtt, error;
    for (std::size_t i = 0; i + 1 < pairs.size(); i += 2) {
      rtt.push_back(pairs[i]);
      error.push_back(pairs[i + 1]);
    }
    const auto r = summarize(rtt);
    const auto e = summarize(error);
    clock.add_row({label, std::to_string(r.count), fixed(r.p50, 1), fixed(r.p99, 1), fixed(e.p50, 1), fixed(e.p99, 1),
                   fixed(e.max, 1), load_average()});
  };
  measure_clock(dds_path(domain), "dds");
  {
    ServerUnderTest server(ServerSpec{});
    Path tcp;
    tcp.transport = "tcp";
    tcp.options.port = server.port();
    tcp.options.client_name = "ddssync-bench";
    measure_clock(tcp, "tcp (aquapoold)");
  }
  report.table("clock_ping, back to back, against the elected reference (dds: the other process) or the server "
               "(tcp); true offset 0, so |offset| is the error",
               clock, "ddssync-clock.csv");
  report.print_written();

  return 0;
}

harness::Command add_ddssync_command(CLI::App& app) {
  const auto options = std::make_shared<DdsSyncOptions>();
  auto* command = app.add_subcommand("ddssync", "DDS barrier round time (2/4/8 members) and clock_ping, no server");
  command->add_option("--members", options->members, "member counts")->check(CLI::Range(1u, 32u))->capture_default_str();
  command->add_option("--frames", options->frames, "measured rounds per member count")->check(CLI::Range(1u, 5000u))
      ->capture_default_str();
  command->add_option("--pings", options->pings, "clock exchanges")->check(CLI::Range(1u, 100000u))->capture_default_str();
  command->add_option("--timeouts-ms", options->timeouts_ms, "barrier timeouts to sweep")
      ->check(CLI::Range(1u, 10000u))->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where the CSV and plot go");
  return {command, [options] { return run_ddssync_bench(*options); }};
}

}  // namespace aquapool::bench::dds
