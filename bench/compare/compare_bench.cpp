#include "bench/compare/compare_bench.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <CLI/CLI.hpp>

#include "bench/compare/link.hpp"
#include "bench/compare/render.hpp"
#include "bench/compare/results.hpp"
#include "bench/compare/run.hpp"
#include "bench/compare/sampler.hpp"
#include "bench/harness/common_options.hpp"
#include "bench/harness/load_average.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/stats.hpp"
#include "client/transport_cli.hpp"

namespace aquapool::bench::compare {

using harness::PlotSpec;
using harness::Report;
using harness::Series;
using harness::Summary;
using harness::Table;
using harness::fixed;
using harness::load_average;
using harness::summarize;
using harness::text;

namespace {

constexpr double kSampleHz = 20;  // the coherence bench's grab rate
constexpr std::uint32_t kSamplerSeed = 20020101;  // any fixed value: the same instants for every system
constexpr double kSettleSeconds = 0.3;  // measured messages before the first sample, and after the last

struct FanoutRow {
  std::string system, note;
  std::uint32_t floats = 0, subscribers = 0;
  std::uint64_t sent = 0, delivered = 0, lost = 0;
  Summary latency_us, publish_us;
  double updates_per_s = 0, mb_per_s = 0;
  // CPU per message, µs: the system's server's, the writer's, and one subscriber's.
  std::optional<double> server_cpu_us, writer_cpu_us, subscriber_cpu_us;
  std::string load;
};

std::string optional_fixed(const std::optional<double>& value) { return value ? fixed(*value, 1) : "-"; }

FanoutRow run_fanout_row(const std::string& system, std::uint32_t floats, std::uint32_t subscribers,
                         const CompareOptions& options) {
  FanoutRow row;
  row.system = system;
  row.floats = floats;
  row.subscribers = subscribers;
  row.load = load_average();
  if (const auto why = system_unavailable(system)) {
    row.note = *why;
    return row;
  }
  RunPlan plan;
  plan.system = system;
  plan.payload_floats = floats;
  plan.peers = subscribers;
  plan.peer_args = {"--role", "subscriber"};
  plan.rate_hz = options.rate_hz;
  plan.warmup_messages = options.warmup_messages;
  plan.measured_messages = static_cast<std::uint64_t>(std::llround(options.seconds * options.rate_hz));
  plan.dds_config = options.dds_config;
  plan.work_dir =
      (options.out_dir / "work" / ("fanout-" + system + "-" + std::to_string(floats) + "-" + std::to_string(subscribers)))
          .string();
  const auto outcome = run_with_peers(plan);

  row.sent = plan.measured_messages;
  const auto last_sequence = outcome.first_measured_sequence + plan.measured_messages - 1;
  std::vector<double> latencies;
  std::uint32_t timed_out = 0;
  for (const auto& file : outcome.result_files) {
    const auto result = read_subscriber_result(file);
    if (!result.saw_end) timed_out += 1;
    std::set<std::uint64_t> distinct;
    for (const auto& d : result.measured) {
      if (d.sequence < outcome.first_measured_sequence || d.sequence > last_sequence) continue;
      if (distinct.insert(d.sequence).second) latencies.push_back(static_cast<double>(d.latency_ns) / 1000.0);
    }
    row.delivered += distinct.size();
    row.lost += plan.measured_messages - distinct.size();
  }
  row.latency_us = summarize(std::move(latencies));
  row.publish_us = summarize(outcome.publish_us);
  row.server_cpu_us = outcome.server_cpu_us_per_message;
  row.writer_cpu_us = outcome.writer_cpu_us_per_message;
  row.subscriber_cpu_us = outcome.peer_cpu_us_per_message;
  if (outcome.measured_seconds > 0) {
    row.updates_per_s = static_cast<double>(row.delivered) / outcome.measured_seconds;
    row.mb_per_s = row.updates_per_s * static_cast<double>(floats * sizeof(float)) / 1e6;
  }
  if (timed_out > 0) row.note = std::to_string(timed_out) + " subscribers never saw End";
  return row;
}

struct CoherenceRow {
  std::string system, mode, note;
  SyncCount count;
  Summary latency_ms;
  double min_display_fps = 0;
  std::string load;
};

CoherenceRow run_coherence_row(const std::string& system, const std::string& mode, const CompareOptions& options) {
  CoherenceRow row;
  row.system = system;
  row.mode = mode;
  row.load = load_average();
  if (const auto why = system_unavailable(system)) {
    row.note = *why;
    return row;
  }
  const double budget_s = mode == "locked" ? options.latency_budget_ms / 1000.0 : 0.0;
  const double window_s = static_cast<double>(options.samples) / kSampleHz;
  RunPlan plan;
  plan.system = system;
  plan.payload_floats = options.coherence_floats;
  plan.peers = options.displays;
  plan.spread_phases = mode == "free";
  plan.align_to_clock = true;
  plan.peer_args = {"--role", "display", "--sync", mode, "--fps", std::to_string(options.display_fps),
                    "--latency-budget-ms", std::to_string(options.latency_budget_ms)};
  plan.rate_hz = options.coherence_rate_hz;
  plan.warmup_messages = options.warmup_messages;
  plan.measured_messages =
      static_cast<std::uint64_t>(std::ceil((budget_s + window_s + 2 * kSettleSeconds) * options.coherence_rate_hz));
  plan.dds_config = options.dds_config;
  plan.work_dir = (options.out_dir / "work" / ("coherence-" + system + "-" + mode)).string();
  const auto outcome = run_with_peers(plan);

  std::vector<std::vector<ShownFrame>> displays;
  row.min_display_fps = 1e9;
  for (const auto& file : outcome.result_files) {
    auto result = read_display_result(file);
    const auto& f = result.frames;
    const double span_s = f.size() > 1 ? static_cast<double>(f.back().present_ns - f.front().present_ns) / 1e9 : 0;
    row.min_display_fps = std::min(row.min_display_fps, span_s > 0 ? static_cast<double>(f.size() - 1) / span_s : 0.0);
    displays.push_back(std::move(result.frames));
  }
  // Sample only where every display is showing measured states: past D and a settle time.
  const auto first_ns = outcome.first_measured_sent_ns + static_cast<std::int64_t>((budget_s + kSettleSeconds) * 1e9);
  row.count = sample_displays(
      displays, jittered_instants(first_ns, static_cast<std::int64_t>(1e9 / kSampleHz), options.samples, kSamplerSeed));
  row.latency_ms = summarize(shown_latencies_ms(displays));
  return row;
}

void plot_p99(const std::vector<FanoutRow>& rows, const CompareOptions& options, Report& report) {
  for (const auto floats : options.floats) {
    std::vector<Series> series;
    for (const auto& system : options.systems) {
      Series s{system, {}, {}};
      for (const auto& row : rows) {
        if (row.system == system && row.floats == floats && row.note.empty() && row.latency_us.count > 0) {
          s.x.push_back(row.subscribers);
          s.y.push_back(row.latency_us.p99);
        }
      }
      if (!s.x.empty()) series.push_back(std::move(s));
    }
    if (series.empty()) continue;
    PlotSpec spec;
    spec.title = "publish to receive p99, " + std::to_string(floats) + " floats at " + fixed(options.rate_hz, 0) +
                 " Hz, subscriber processes on one host";
    spec.x_label = "subscriber processes";
    spec.y_label = "p99 latency (us)";
    spec.log_y = true;
    report.plot("compare_p99_" + std::to_string(floats) + "_floats.png", spec, series);
  }
}

}  // namespace

CompareOptions quick_compare_options(CompareOptions options) {
  options.subscribers = {1, 3};
  options.floats = {100};
  options.seconds = 0.5;
  options.warmup_messages = 5;
  options.samples = 10;
  options.skip_render = true;  // covered by coherence_dds_integration_test; nodes take seconds to start
  return options;
}

int run_compare_bench(const CompareOptions& options) {
  for (const auto& system : options.systems) system_unavailable(system);  // rejects unknown names up front
  Report report(options.out_dir, std::cout);
  std::cout << "compare: load average " << load_average() << " at start (2 shared cores; see each row's load_1m)\n";
  bool failed = false;

  if (!options.skip_fanout) {
    std::vector<FanoutRow> rows;
    for (const auto floats : options.floats) {
      for (const auto subscribers : options.subscribers) {
        for (const auto& system : options.systems) {
          std::cerr << "compare fan-out: " << system << ", " << subscribers << " subscribers x " << floats << " floats\n";
          try {
            rows.push_back(run_fanout_row(system, floats, subscribers, options));
          } catch (const std::exception& e) {
            FanoutRow row;
            row.system = system;
            row.floats = floats;
            row.subscribers = subscribers;
            row.note = std::string("failed: ") + e.what();
            row.load = load_average();
            rows.push_back(row);
            failed = true;
          }
        }
      }
    }
    Table table({"system", "floats", "subscribers", "sent", "delivered", "lost", "p50_us", "p99_us", "max_us",
                 "updates_per_s", "MB_per_s", "publish_p50_us", "publish_p99_us", "server_cpu_us_per_msg",
                 "writer_cpu_us_per_msg", "subscriber_cpu_us_per_msg", "load_1m", "note"});
    for (const auto& r : rows) {
      const bool ran = r.note.empty() || r.sent > 0;
      table.add_row({r.system, std::to_string(r.floats), std::to_string(r.subscribers), ran ? std::to_string(r.sent) : "-",
                     ran ? std::to_string(r.delivered) : "-", ran ? std::to_string(r.lost) : "-",
                     ran ? fixed(r.latency_us.p50, 1) : "-", ran ? fixed(r.latency_us.p99, 1) : "-",
                     ran ? fixed(r.latency_us.max, 1) : "-", ran ? fixed(r.updates_per_s, 1) : "-",
                     ran ? fixed(r.mb_per_s, 3) : "-", ran ? fixed(r.publish_us.p50, 1) : "-",
                     ran ? fixed(r.publish_us.p99, 1) : "-", optional_fixed(r.server_cpu_us),
                     optional_fixed(r.writer_cpu_us), optional_fixed(r.subscriber_cpu_us), r.load, r.note});
    }
    report.table(text("fan-out, publish to receive (CLOCK_MONOTONIC in the payload), ", fixed(options.rate_hz, 0),
                      " Hz, ", options.seconds, " s per row, one writer, subscriber processes"),
                 table, "compare_fanout.csv");
    plot_p99(rows, options, report);
  }

  if (!options.skip_coherence) {
    std::vector<CoherenceRow> rows;
    for (const auto& mode : options.modes) {
      for (const auto& system : options.systems) {
        std::cerr << "compare coherence: " << system << ", " << mode << "\n";
        try {
          rows.push_back(run_coherence_row(system, mode, options));
        } catch (const std::exception& e) {
          CoherenceRow row;
          row.system = system;
          row.mode = mode;
          row.note = std::string("failed: ") + e.what();
          row.load = load_average();
          rows.push_back(row);
          failed = true;
        }
      }
    }
    Table table({"system", "mode", "displays", "rate_hz", "samples", "out_of_sync", "1_step", "2+_steps", "missing",
                 "latency_p50_ms", "latency_p99_ms", "min_display_fps", "load_1m", "note"});
    for (const auto& r : rows) {
      const bool ran = r.note.empty();
      table.add_row({r.system, r.mode, std::to_string(options.displays), fixed(options.coherence_rate_hz, 0),
                     ran ? std::to_string(r.count.samples) : "-", ran ? std::to_string(r.count.out_of_sync) : "-",
                     ran ? std::to_string(r.count.one_step) : "-", ran ? std::to_string(r.count.more_steps) : "-",
                     ran ? std::to_string(r.count.missing) : "-", ran ? fixed(r.latency_ms.p50, 1) : "-",
                     ran ? fixed(r.latency_ms.p99, 1) : "-", ran ? fixed(r.min_display_fps, 1) : "-", r.load, r.note});
    }
    report.table(text("coherence, Test B at state level, no rendering: ", options.displays, " display processes at ",
                      fixed(options.display_fps, 0), " fps, writer at ", fixed(options.coherence_rate_hz, 0),
                      " Hz, sampled ", options.samples, " times at 20 Hz; locked D = ",
                      fixed(options.latency_budget_ms, 0), " ms"),
                 table, "compare_coherence.csv");
    if (!options.skip_render && !run_render_coherence(options, report)) failed = true;
  }
  report.print_written();

  return failed ? 1 : 0;
}

harness::Command add_compare_command(CLI::App& app) {
  const auto options = std::make_shared<CompareOptions>();
  const auto quick = std::make_shared<bool>(false);
  auto* command = app.add_subcommand("compare", "aquapool over TCP and DDS against Redis pub/sub and ZeroMQ");
  command->add_option("--systems", options->systems, "aquapool-tcp, aquapool-dds, redis, zeromq")
      ->check(CLI::IsMember({"aquapool-tcp", "aquapool-dds", "redis", "zeromq"}))->capture_default_str();
  command->add_option("--subscribers", options->subscribers, "fan-out: subscriber processes")
      ->check(CLI::Range(1u, 60u))->capture_default_str();
  command->add_option("--floats", options->floats, "fan-out: floats per message")
      ->check(CLI::Range(6u, 1000000u))->capture_default_str();
  command->add_option("--rate", options->rate_hz, "fan-out: messages per second")->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  harness::add_seconds_option(*command, options->seconds, "fan-out: measured seconds per row")
      ->check(CLI::Range(0.1, 600.0));
  command->add_option("--modes", options->modes, "coherence: free, locked")
      ->check(CLI::IsMember({"free", "locked"}))->capture_default_str();
  command->add_option("--displays", options->displays, "coherence: display processes")
      ->check(CLI::Range(2u, 30u))->capture_default_str();
  command->add_option("--samples", options->samples, "coherence: samples (state level) and grabs (render nodes) at 20 Hz")
      ->check(CLI::Range(1u, 100000u))->capture_default_str();
  command->add_option("--latency-budget-ms", options->latency_budget_ms, "coherence, locked: D")
      ->check(CLI::Range(0.0, 5000.0))->capture_default_str();
  command->add_option("--dds-config", options->dds_config, "aquapool-dds: loopback (default) | lan | a Cyclone DDS XML file");
  command->add_flag("--skip-fanout", options->skip_fanout, "coherence rows only");
  command->add_flag("--skip-coherence", options->skip_coherence, "fan-out rows only");
  command->add_flag("--skip-render", options->skip_render, "coherence at state level only, no render nodes");
  command->add_option("--render-nodes", options->render_nodes, "coherence with render nodes: aquapool-node processes")
      ->check(CLI::Range(2u, 8u))->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where tables, CSV and plots go");
  command->add_flag("--quick", *quick, "smoke run: 1 and 3 subscribers x 100 floats, 0.5 s, 10 samples");
  return {command, [options, quick] {
            CompareOptions run = *quick ? quick_compare_options(*options) : *options;
            // The same names as every client's --dds-config (loopback, lan), or a file.
            if (!run.dds_config.empty()) run.dds_config = client::resolve_dds_config(run.dds_config);
            return run_compare_bench(run);
          }};
}

}  // namespace aquapool::bench::compare
