#include "bench/coherence/coherence_bench.hpp"

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <random>

#include <CLI/CLI.hpp>

#include "bench/coherence/run.hpp"
#include "bench/harness/common_options.hpp"
#include "bench/harness/load_average.hpp"
#include "bench/harness/remote_host.hpp"
#include "bench/harness/report.hpp"
#include "client/data_files.hpp"
#include "client/transport_cli.hpp"

namespace aquapool::bench::coherence {

using harness::PlotSpec;
using harness::RemoteHost;
using harness::Report;
using harness::Series;
using harness::Table;
using harness::fixed;
using harness::load_average;
using harness::text;

namespace {

// What the paper reports (SIGRAD 2002, AQUA paper §3), for the side-by-side column.
std::string paper_figure(const std::string& test, double rate, std::uint32_t objects) {
  if (test == "S") return "-";
  if (test == "A") {
    if (rate == 10) return "1";
    if (rate == 20) return "7";
    if (rate == 30) return "6";
    return "<=11";
  }
  if (test == "B") return rate == 10 ? "3" : "<A";
  if (objects <= 100) return "1-4";
  if (objects == 180) return "7";
  if (objects == 200) return "~10";
  return "-";  // the paper gives no figure for this count
}

constexpr std::uint32_t kScaleNodes = 30;

struct Row {
  std::string test, mode;
  double rate = 0;
  std::uint32_t objects = 1;
  std::vector<RunResult> runs;
  // The run whose out_of_sync is the median: its other figures stand for the cell.
  const RunResult& median() const {
    std::vector<std::size_t> order(runs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return runs[a].out_of_sync < runs[b].out_of_sync; });
    return runs[order[order.size() / 2]];
  }
  std::uint32_t fewest() const {
    std::uint32_t n = runs.front().out_of_sync;
    for (const auto& r : runs) n = std::min(n, r.out_of_sync);
    return n;
  }
  std::uint32_t most() const {
    std::uint32_t n = 0;
    for (const auto& r : runs) n = std::max(n, r.out_of_sync);
    return n;
  }
};

std::string share(std::uint32_t part, std::uint32_t whole) {
  return whole == 0 ? "-" : fixed(100.0 * part / whole, 0);
}

void add_row(Table& table, const Row& r) {
  const auto& s = r.median();
  std::uint32_t two_plus = 0;
  for (std::size_t k = 2; k < s.steps_by_pixels.size(); ++k) two_plus += s.steps_by_pixels[k];
  table.add_row({r.test, r.mode, fixed(r.rate, 0), std::to_string(r.objects), std::to_string(s.grabs),
                 std::to_string(s.out_of_sync), std::to_string(r.fewest()), std::to_string(r.most()),
                 std::to_string(r.runs.size()), r.mode == "free" ? fixed(s.model_expected, 1) : "-",
                 paper_figure(r.test, r.rate, r.objects),
                 std::to_string(s.steps_by_pixels.size() > 1 ? s.steps_by_pixels[1] : 0), std::to_string(two_plus),
                 share(s.classifier_agrees, s.grabs), fixed(s.commit_to_present_ms.p50, 1),
                 fixed(s.commit_to_present_ms.p99, 1), s.grid_hz > 0 ? fixed(s.grid_hz, 1) : "-",
                 s.budget_ms > 0 ? fixed(s.budget_ms, 1) : "-",
                 s.present_spread_us.count > 0 ? fixed(s.present_spread_us.p50, 1) : "-",
                 s.present_spread_us.count > 0 ? fixed(s.present_spread_us.max, 1) : "-",
                 s.screen_grabs > 0 ? std::to_string(s.screen_out_of_sync) : "-",
                 s.screen_grabs > 0 ? share(s.screen_agrees_with_taps, s.screen_grabs) : "-",
                 fixed(s.min_node_fps, 1), std::to_string(s.missing)});
}

Series spread_series(const std::string& title) { return Series{title, {}, {}}; }

void add_point(Series& s, double x, const Row& r) {
  s.x.push_back(x);
  s.y.push_back(r.median().out_of_sync);
  s.y_min.push_back(r.fewest());
  s.y_max.push_back(r.most());
}

void write_plots(const std::vector<Row>& rows, Report& report, std::uint32_t grabs) {
  const std::string per = " per " + std::to_string(grabs);
  const std::string of = "out-of-sync grabs of " + std::to_string(grabs) + " (median; bars: min-max of the runs)";
  // Every cell by mode as bars: the quick run's one cell, and an overview of any run.
  {
    std::vector<Series> series;
    std::vector<std::pair<double, std::string>> tics;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      auto s = spread_series(r.mode);
      add_point(s, static_cast<double>(i), r);
      series.push_back(s);
      tics.emplace_back(static_cast<double>(i), r.test + " " + r.mode + " " +
                                                    (r.test == "C" ? std::to_string(r.objects) + " obj"
                                                                   : fixed(r.rate, 0) + " Hz"));
    }
    PlotSpec spec{"Out-of-sync grabs" + per, "cell", of};
    spec.bars = true;
    spec.x_tics = tics;
    if (rows.size() <= 24) report.plot("out-of-sync-by-mode.png", spec, series);
  }
  for (const std::string test : {"A", "B"}) {
    std::map<std::string, Series> by_mode;
    for (const auto& r : rows) {
      if (r.test != test) continue;
      auto& s = by_mode[r.mode];
      s.title = r.mode;
      add_point(s, r.rate, r);
    }
    if (by_mode.empty()) continue;
    std::vector<Series> series;
    for (auto& [mode, s] : by_mode) series.push_back(s);
    if (test == "A") series.push_back({"paper (Test A)", {10, 20, 30}, {1, 7, 6}});
    if (test == "B") series.push_back({"paper (Test B)", {10}, {3}});
    report.plot("test-" + test + "-out-of-sync.png",
                {"Test " + test + ": out-of-sync grabs" + per + " against update rate", "update rate (Hz)", of}, series);
  }
  std::map<std::string, Series> by_mode;
  for (const auto& r : rows) {
    if (r.test != "C") continue;
    auto& s = by_mode[r.mode];
    s.title = r.mode;
    add_point(s, r.objects, r);
  }
  if (!by_mode.empty()) {
    std::vector<Series> series;
    for (auto& [mode, s] : by_mode) series.push_back(s);
    series.push_back({"paper (Test C)", {100, 180, 200}, {4, 7, 10}});
    report.plot("test-C-out-of-sync.png",
                {"Test C: out-of-sync grabs" + per + " against shared objects (10 Hz)", "shared objects", of}, series);
  }
  // The paper's Tables 1 and 2: differing pixels per grab, sorted, first 20, free mode.
  for (const std::string test : {"A", "B"}) {
    std::vector<Series> series;
    for (const auto& r : rows) {
      if (r.test != test || r.mode != "free") continue;
      Series s{fixed(r.rate, 0) + " Hz", {}, {}};
      const auto& median = r.median();
      for (std::size_t i = 0; i < 20 && i < median.pixel_differences.size(); ++i) {
        s.x.push_back(static_cast<double>(i + 1));
        s.y.push_back(static_cast<double>(median.pixel_differences[i]));
      }
      series.push_back(s);
    }
    if (series.empty()) continue;
    report.plot("test-" + test + "-sorted-differences.png",
                {"Test " + test + " (free): differing pixels per grab, sorted descending", "rank", "differing pixels"},
                series);
  }
}

}  // namespace

CoherenceOptions quick_coherence_options(CoherenceOptions options) {
  options.tests = {"B"};
  options.rates = {30};
  options.repeats = 1;
  return options;
}

int run_coherence_bench(const CoherenceOptions& o) {

  Report report(o.out_dir, std::cout);
  std::string no_netns_reason;
  const bool netns = RemoteHost::available(no_netns_reason);

  std::vector<RunSpec> specs;
  std::vector<Row> rows;
  for (const auto& test : o.tests) {
    if (test != "A" && test != "B" && test != "C" && test != "S") {
      throw std::invalid_argument("unknown test '" + test + "' (A, B, C or S)");
    }
    if ((test == "A" || test == "C") && o.transport.transport == "dds") {
      std::cout << "Test " << test << " places aquapoold on a remote host; over DDS there is none, so it is skipped "
                << "(aquapool-bench multihost runs nodes in namespaces over DDS)\n";
      continue;
    }
    if ((test == "A" || test == "C") && !netns) {
      std::cout << "Test " << test << " needs a remote host namespace and is skipped: " << no_netns_reason << "\n";
      continue;
    }
    for (const auto& mode_name : o.modes) {
      const auto mode = node::sync_mode_from_name(mode_name);
      if (!mode) throw std::invalid_argument("unknown sync mode '" + mode_name + "'");
      const std::vector<double> rates = test == "C" ? std::vector<double>{10} : test == "S" ? std::vector<double>{30} : o.rates;
      // Test S: 625 data elements of 16 floats = 10,000 shared floats per commit.
      const std::vector<std::uint32_t> objects =
          test == "C" ? o.objects : test == "S" ? std::vector<std::uint32_t>{625} : std::vector<std::uint32_t>{1};
      for (double rate : rates) {
        for (std::uint32_t n : objects) {
          RunSpec spec;
          spec.mode = *mode;
          spec.update_hz = rate;
          spec.objects = n;
          spec.remote_server = test == "A" || test == "C";
          spec.nodes = test == "S" ? kScaleNodes : o.nodes;
          spec.width = o.width;
          spec.height = o.height;
          if (test == "S") {
            spec.width = 160;  // 30 small viewports: the cost is the fan-out, not the pixels
            spec.height = 120;
          }
          spec.grabs = o.grabs;
          spec.fps = o.fps;
          spec.latency_budget_ms = o.latency_budget_ms;
          spec.barrier_present_lead_ms = o.barrier_present_lead_ms.value_or(test == "S" ? 25 : 5);
          spec.extra_draw_ms = o.extra_draw_ms;
          spec.clock = o.clock;
          spec.windows = o.present == "window";
          spec.grab_screen = o.grab == "screen";
          spec.transport = o.transport;
          spec.scene = test == "C" ? o.scene.parent_path() / "fans-200.json" : o.scene;
          if (test == "C") spec.grid_count = n;
          spec.work_dir = o.out_dir / "runs" / (test + "-" + mode_name + "-" + fixed(rate, 0) + "hz-" + std::to_string(n));
          specs.push_back(spec);
          rows.push_back({test, mode_name, rate, n, {}});
        }
      }
    }
  }

  const std::uint64_t seed = o.seed ? *o.seed : std::random_device{}();
  std::cout << "grab instants: one at random in each 50 ms slot, seed " << seed << " (--seed " << seed
            << " repeats them); " << o.repeats << " run(s) a cell; 1-minute load before: " << load_average()
            << "\n";
  Table table({"test", "mode", "rate_hz", "objects", "grabs", "out_of_sync", "out_of_sync_min", "out_of_sync_max",
               "runs", "model_expected", "paper", "1_step", "2+_steps", "version_agree_%", "latency_p50_ms",
               "latency_p99_ms", "grid_hz", "locked_d_ms", "present_spread_p50_us", "present_spread_max_us",
               "screen_out_of_sync", "screen_tap_agree_%",
               "min_node_fps", "missing"});
  for (std::size_t i = 0; i < specs.size(); ++i) {
    std::cerr << "[" << i + 1 << "/" << specs.size() << "] Test " << rows[i].test << ", " << rows[i].mode << ", "
              << rows[i].rate << " Hz, " << rows[i].objects << " objects ..." << std::flush;
    for (std::uint32_t k = 0; k < o.repeats; ++k) {
      RunSpec spec = specs[i];
      spec.seed = seed + 1000 * i + k;
      spec.work_dir = specs[i].work_dir / ("run-" + std::to_string(k));
      rows[i].runs.push_back(run_coherence(spec));
      std::cerr << " " << rows[i].runs.back().out_of_sync << std::flush;
    }
    std::cerr << " of " << rows[i].runs.back().grabs << " out of sync\n";
    add_row(table, rows[i]);
  }
  report.table(text("Frame coherence over ", o.transport.transport, ": ", o.nodes, " nodes at ", o.width, "x",
                    o.height, ", ", o.fps, " fps, grabbed at 20 Hz; latency = commit to present of the grabbed "
                    "frames; locked budget D = ", o.latency_budget_ms, " ms; barrier present lead ",
                    o.barrier_present_lead_ms ? std::to_string(*o.barrier_present_lead_ms) + " ms"
                                              : "5 ms (Test S 25 ms)",
                    "; node clocks: ", o.clock == "auto" ? "this host's one clock" : "estimated from pings",
                    "; out_of_sync is the median of the runs"),
               table, "coherence.csv");
  write_plots(rows, report, o.grabs);
  report.print_written();

  return 0;
}

harness::Command add_coherence_command(CLI::App& app) {
  const auto options = std::make_shared<CoherenceOptions>();
  const auto quick = std::make_shared<bool>(false);
  options->scene = client::data_file("scenes/fan.json");
  auto* command = app.add_subcommand("coherence", "the AQUA paper's Tests A, B, C and a scale test S in every sync mode");
  command->add_option("--tests", options->tests,
                      "A (remote server), B (same host), C (object count), S (30 nodes, 10,000 floats)")
      ->capture_default_str();
  command->add_option("--modes", options->modes, "free, locked, barrier")->capture_default_str();
  command->add_option("--rates", options->rates, "update rates of Tests A and B, Hz")->capture_default_str();
  command->add_option("--objects", options->objects, "shared object counts of Test C")->capture_default_str();
  command->add_option("--nodes", options->nodes, "render nodes")->check(CLI::Range(2u, 64u))
      ->capture_default_str();
  command->add_option("--grabs", options->grabs, "grabs per run (20 Hz)")->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  command->add_option("--fps", options->fps, "node refresh rate")->capture_default_str();
  command->add_option("--width", options->width, "node frame width")->check(CLI::Range(16u, 4096u))
      ->capture_default_str();
  command->add_option("--height", options->height, "node frame height")->check(CLI::Range(16u, 4096u))
      ->capture_default_str();
  command->add_option("--latency-budget-ms", options->latency_budget_ms, "locked mode's D")
      ->capture_default_str();
  command->add_option("--scene", options->scene, "scene of Tests A and B (Test C: fans-200.json beside it)")
      ->check(CLI::ExistingFile)->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where tables, CSV and plots go");
  command->add_option("--repeats", options->repeats, "runs of each cell (median and spread); --quick: 1")
      ->check(CLI::Range(1u, 100u))->capture_default_str();
  command->add_option("--seed", options->seed, "seed of the grab instants (default: random, printed)");
  command->add_option("--barrier-present-lead-ms", options->barrier_present_lead_ms,
                      "barrier: a swap release is presented this long after it (default 5, Test S 25)")
      ->check(CLI::Range(0, 1000));
  command->add_option("--extra-draw-ms", options->extra_draw_ms, "the last node draws this much slower")
      ->check(CLI::Range(0u, 1000u))->capture_default_str();
  command->add_option("--clock", options->clock,
                      "the nodes' clock: auto (this host's one clock) | estimate (from pings, as across hosts)")
      ->check(CLI::IsMember({"auto", "estimate"}))->capture_default_str();
  command->add_option("--present", options->present, "offscreen | window (X11 windows side by side on $DISPLAY)")
      ->check(CLI::IsMember({"offscreen", "window"}))->capture_default_str();
  command->add_option("--grab", options->grab,
                      "tap (the frame taps) | screen (the X screen at each instant as well; implies --present window)")
      ->check(CLI::IsMember({"tap", "screen"}))->capture_default_str();
  command->add_flag("--quick", *quick, "Test B at 30 Hz only, every mode, one run: the README's main job");
  client::add_transport_choice(*command, options->transport);
  return {command,
          [options, quick] { return run_coherence_bench(*quick ? quick_coherence_options(*options) : *options); }};
}

}  // namespace aquapool::bench::coherence
