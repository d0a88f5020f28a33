#include "bench/latency/tracking_bench.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/room.hpp"
#include "bench/harness/stats.hpp"
#include "bench/harness/table.hpp"
#include "client/data_files.hpp"
#include "client/transport_cli.hpp"
#include "node/frame_tap.hpp"
#include "tracking/pose.hpp"
#include "tracking/prediction.hpp"
#include "tracking/prediction_score.hpp"
#include "tracking/tracking_config.hpp"

namespace aquapool::bench::latency {

using harness::ChildProcess;
using harness::Report;
using harness::Room;
using harness::Series;
using harness::Summary;
using harness::Table;
using harness::fixed;
using harness::summarize;

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kGrabHz = 20;             // the paper's grabber
constexpr double kEyesAgreeM = 1e-4;       // 0.1 mm: the same eye, up to float rounding
constexpr std::int64_t kWarmupNs = 1'000'000'000;  // the tracker and nodes settle in
constexpr int kCostPasses = 9;

struct ModeResult {
  std::string mode;
  Summary m2p_ms;
  std::vector<double> m2p_samples;
  std::uint32_t grabs = 0, agree = 0, same_sample = 0, missing = 0;
  Summary spread_mm;
  double min_node_fps = 0;
};

// Every frame each tap showed, by frame number (the ring turns over in 250 ms; this
// polls every 40 ms).
using FrameLog = std::map<std::uint64_t, node::FrameInfo>;

const node::FrameInfo* shown_at(const FrameLog& log, std::int64_t t) {
  const node::FrameInfo* best = nullptr;
  for (const auto& [n, info] : log) {
    if (info.present_time_ns <= t && (!best || info.present_time_ns > best->present_time_ns)) best = &info;
  }
  return best;
}

ModeResult measure_mode(const TrackingBenchOptions& o, const std::string& mode, const std::string& run_id) {
  const auto dir = o.out_dir / mode;
  Room room({.config = o.config, .out_dir = dir, .update_hz = 30, .transport = o.transport});
  if (!room.head_tracked()) throw std::runtime_error(o.config.string() + " has no 'tracking' section");
  const auto& displays = room.displays();
  std::vector<std::string> taps;
  std::vector<ChildProcess> nodes;
  for (std::size_t i = 0; i < displays.size(); ++i) {
    taps.push_back(node::tap_name(run_id + "-" + mode, displays[i]));
    nodes.emplace_back(room.node_spec(
        i, {"--sync", mode, "--fps", std::to_string(o.fps), "--seconds", std::to_string(o.seconds), "--tap", taps.back(),
            "--latency-budget-ms", std::to_string(o.latency_budget_ms), "--barrier-members",
            std::to_string(displays.size()), "--prediction", o.node_prediction}));
  }

  std::vector<FrameLog> logs(displays.size());
  std::vector<std::unique_ptr<node::FrameTapReader>> readers(displays.size());
  const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<int>(o.seconds * 1000) + 30000);
  for (bool any_running = true; any_running && Clock::now() < deadline;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    any_running = false;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (nodes[i].running()) any_running = true;
      if (!readers[i]) {
        try {
          readers[i] = std::make_unique<node::FrameTapReader>(taps[i]);
        } catch (const std::runtime_error&) {
          continue;  // not presenting yet
        }
      }
      for (const auto& info : readers[i]->recent_infos()) logs[i].emplace(info.frame, info);
    }
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (const int code = nodes[i].stop(); code != 0) {
      throw std::runtime_error("node '" + displays[i] + "' exited with " + std::to_string(code) + "; see " +
                               (dir / (displays[i] + ".log")).string());
    }
  }

  ModeResult r;
  r.mode = mode;
  std::int64_t first = 0, last = std::numeric_limits<std::int64_t>::max();
  r.min_node_fps = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < logs.size(); ++i) {
    if (logs[i].size() < 2) throw std::runtime_error("node '" + displays[i] + "' presented no frames to its tap");
    const auto& begin = logs[i].begin()->second;
    const auto& end = logs[i].rbegin()->second;
    first = std::max(first, begin.present_time_ns);
    last = std::min(last, end.present_time_ns);
    r.min_node_fps = std::min(r.min_node_fps, static_cast<double>(logs[i].size() - 1) * 1e9 /
                                                  static_cast<double>(end.present_time_ns - begin.present_time_ns));
  }
  // Motion to photon: the tracker and the nodes share this host's CLOCK_MONOTONIC,
  // which is also the server's clock (or over DDS the clock reference's), so sample
  // stamps and present times compare.
  for (std::size_t i = 0; i < logs.size(); ++i) {
    if (room.display_sensors()[i] < 0) continue;
    std::int64_t newest_used = 0;
    for (const auto& [n, info] : logs[i]) {
      if (info.sensor_time_ns <= newest_used || info.present_time_ns < first + kWarmupNs) continue;
      newest_used = info.sensor_time_ns;
      r.m2p_samples.push_back(static_cast<double>(info.present_time_ns - info.sensor_time_ns) * 1e-6);
    }
  }
  r.m2p_ms = summarize(r.m2p_samples);

  // Coherence of each user's displays at the grab instants.
  std::map<int, std::vector<std::size_t>> users;
  for (std::size_t i = 0; i < logs.size(); ++i) {
    if (room.display_sensors()[i] >= 0) users[room.display_sensors()[i]].push_back(i);
  }
  std::vector<double> spreads;
  const auto step = static_cast<std::int64_t>(1e9 / kGrabHz);
  for (std::int64_t g = first + kWarmupNs; g <= last; g += step) {
    for (const auto& [sensor, shown_by] : users) {
      if (shown_by.size() < 2) continue;
      std::vector<const node::FrameInfo*> frames;
      for (auto i : shown_by) frames.push_back(shown_at(logs[i], g));
      if (std::find(frames.begin(), frames.end(), nullptr) != frames.end()) {
        ++r.missing;
        continue;
      }
      double spread = 0;
      bool one_sample = true;
      for (const auto* a : frames) {
        one_sample = one_sample && a->sensor_version == frames.front()->sensor_version;
        for (const auto* b : frames) {
          spread = std::max(spread, (Eigen::Vector3f(a->eye.data()) - Eigen::Vector3f(b->eye.data())).cast<double>().norm());
        }
      }
      ++r.grabs;
      if (spread < kEyesAgreeM) ++r.agree;
      if (one_sample) ++r.same_sample;
      spreads.push_back(spread * 1000);
    }
  }
  r.spread_mm = summarize(spreads);
  return r;
}

struct PredictionRow {
  std::string method, source;
  double horizon_ms = 0;
  Summary error_mm;
  double cost_ns = 0;
};

// Scores one predictor at one horizon against user 0's true walk (the tracker's rate,
// Gaussian noise; tracking/prediction_score.hpp).
PredictionRow score_walk(const tracking::TrackingConfig& config, const pools::ProjectorElement& projector,
                         tracking::Prediction method, double horizon_ms, double noise_mm, double walk_seconds) {
  const tracking::SyntheticWalk walk(config.users.at(0));
  const auto score = tracking::score_prediction([&walk](double t) { return walk.at(t); }, projector, method,
                                                {.rate_hz = config.rate_hz, .noise_mm = noise_mm, .seed = config.seed,
                                                 .seconds = walk_seconds, .horizon_ms = horizon_ms,
                                                 .cost_passes = kCostPasses});
  PredictionRow row;
  row.method = std::string(tracking::prediction_name(method));
  row.horizon_ms = horizon_ms;
  row.error_mm = summarize(score.errors_mm);
  row.cost_ns = score.cost_ns;
  return row;
}

}  // namespace

pools::ProjectorElement first_bound_projector(const std::filesystem::path& config_path) {
  std::ifstream in(config_path);
  const auto config = nlohmann::json::parse(in);
  for (const auto& p : config.at("projectors")) {
    if (p.value("sensor", -1) == 0) {
      pools::ProjectorElement e;
      e.eye_separation = p.value("eye_separation", e.eye_separation);
      if (p.contains("head_to_eye")) e.head_to_eye = p["head_to_eye"].get<pools::Vec3>();
      return e;
    }
  }
  throw std::runtime_error(config_path.string() + ": no projector is bound to sensor 0");
}

int run_tracking_bench(const TrackingBenchOptions& o) {
  Report report(o.out_dir, std::cout);
  const auto config = tracking::load_tracking_config(o.config);
  const std::string run_id = std::to_string(getpid());

  std::vector<ModeResult> modes;
  Table latency({"mode", "sample_hz", "fps", "m2p_samples", "m2p_p50_ms", "m2p_p99_ms", "user_grabs", "eyes_agree_%", "same_sample_%",
                 "eye_spread_p99_mm", "eye_spread_max_mm", "min_node_fps", "missing"});
  std::vector<Series> cdf;
  for (const auto& mode : o.modes) {
    std::cout << "tracking: " << mode << " mode over " << o.transport.transport << ", " << o.seconds << " s ..." << std::endl;
    auto r = measure_mode(o, mode, run_id);
    latency.add_row({mode, fixed(config.rate_hz, 0), fixed(o.fps, 0), std::to_string(r.m2p_ms.count),
                     fixed(r.m2p_ms.p50, 1), fixed(r.m2p_ms.p99, 1), std::to_string(r.grabs),
                     r.grabs == 0 ? "-" : fixed(100.0 * r.agree / r.grabs, 0),
                     r.grabs == 0 ? "-" : fixed(100.0 * r.same_sample / r.grabs, 0), fixed(r.spread_mm.p99, 2),
                     fixed(r.spread_mm.max, 2), fixed(r.min_node_fps, 1), std::to_string(r.missing)});
    Series s{mode, {}, {}};
    std::sort(r.m2p_samples.begin(), r.m2p_samples.end());
    for (std::size_t i = 0; i < r.m2p_samples.size(); ++i) {
      s.x.push_back(r.m2p_samples[i]);
      s.y.push_back(static_cast<double>(i + 1) / static_cast<double>(r.m2p_samples.size()));
    }
    cdf.push_back(std::move(s));
    modes.push_back(std::move(r));
  }
  report.table("motion to photon and the eyes of each user's displays (AQUA config, over " + o.transport.transport + ")",
               latency, "tracking_latency.csv");
  report.plot("tracking_m2p.png",
              {"Motion to photon per sync mode (AQUA room, " + fixed(config.rate_hz, 0) + " Hz walk, " +
                   fixed(o.fps, 0) + " fps)",
               "sample stamp to present of the first frame using it, ms", "fraction of samples"},
              cdf);

  const auto projector = first_bound_projector(o.config);
  Table prediction({"prediction", "horizon_ms", "horizon_from", "error_p50_mm", "error_p99_mm", "cost_ns"});
  std::map<std::string, Series> by_method;
  for (const auto& name : o.predictions) {
    const auto method = tracking::prediction_from_name(name);
    if (!method) throw std::runtime_error("--predictions: unknown '" + name + "' (none, velocity, acceleration)");
    std::vector<std::pair<double, std::string>> horizons;
    for (double h : o.horizons_ms) horizons.emplace_back(h, "sweep");
    for (const auto& m : modes) horizons.emplace_back(m.m2p_ms.p50, m.mode + " p50");
    for (const auto& [h, source] : horizons) {
      const auto row = score_walk(config, projector, *method, h, o.noise_mm, o.walk_seconds);
      prediction.add_row({row.method, fixed(h, 1), source, fixed(row.error_mm.p50, 2), fixed(row.error_mm.p99, 2),
                          fixed(row.cost_ns, 0)});
      if (source == "sweep") {
        auto& s = by_method[name];
        s.title = name;
        s.x.push_back(h);
        s.y.push_back(row.error_mm.p50);
      }
    }
  }
  report.table("prediction: eye error against the walk's true path (noise " + fixed(o.noise_mm, 1) + " mm, " +
                   fixed(config.rate_hz, 0) + " Hz) and cost",
               prediction, "tracking_prediction.csv");
  std::vector<Series> series;
  for (auto& [name, s] : by_method) series.push_back(std::move(s));
  report.plot("tracking_prediction.png",
              {"Eye-position error of head prediction (median)", "prediction horizon, ms", "eye error, mm"}, series);
  report.print_written();

  return 0;
}

harness::Command add_tracking_command(CLI::App& app) {
  const auto options = std::make_shared<TrackingBenchOptions>();
  options->config = client::data_file("deploy/aqua-room.json");
  auto* command = app.add_subcommand("tracking", "head tracking: motion-to-photon per sync mode, prediction error and cost");
  command->add_option("--config", options->config, "cluster config with a 'tracking' section")
      ->check(CLI::ExistingFile)->capture_default_str();
  command->add_option("--modes", options->modes, "free, locked, barrier")->capture_default_str();
  harness::add_seconds_option(*command, options->seconds, "measured seconds per mode")->check(CLI::Range(2.0, 600.0));
  command->add_option("--fps", options->fps, "node refresh rate")->check(CLI::Range(1.0, 240.0))->capture_default_str();
  command->add_option("--node-prediction", options->node_prediction, "the nodes' --prediction")
      ->check(CLI::IsMember({"none", "velocity", "acceleration"}))->capture_default_str();
  command->add_option("--predictions", options->predictions, "predictors scored")->capture_default_str();
  command->add_option("--horizons-ms", options->horizons_ms, "prediction horizons swept")->capture_default_str();
  command->add_option("--noise-mm", options->noise_mm, "sensor noise of the scored walk")
      ->check(CLI::Range(0.0, 100.0))->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where tables, CSV and plots go");
  client::add_transport_choice(*command, options->transport);
  return {command, [options] { return run_tracking_bench(*options); }};
}

}  // namespace aquapool::bench::latency
