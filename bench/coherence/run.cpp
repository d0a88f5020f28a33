#include "bench/coherence/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>

#include <unistd.h>

#include "bench/coherence/grab_instants.hpp"
#include "bench/coherence/pixel_classifier.hpp"
#include "bench/coherence/screen_grabber.hpp"
#include "bench/harness/child_process.hpp"
#include "bench/harness/remote_host.hpp"
#include "bench/harness/server_under_test.hpp"
#include "node/frame_tap.hpp"
#include "protocol/steady_clock.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "render/scene_file.hpp"
#include "render/view.hpp"

namespace aquapool::bench::coherence {

using harness::ChildProcess;
using harness::ChildSpec;
using harness::RemoteHost;
using harness::ServerSpec;
using harness::ServerUnderTest;
using harness::executable_dir;
using harness::summarize;

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kSpeedDegPerS = 360;  // the paper's fan
constexpr std::size_t kCalibratedSteps = 4;

void sleep_until_ns(std::int64_t t) {
  const auto wait = t - protocol::steady_now_ns();
  if (wait > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
}

render::Image to_image(const node::TappedFrame& frame) {
  render::Image image(frame.width, frame.height);
  image.bytes() = frame.rgba;
  return image;
}

// Renders the scene as the nodes do (the scene's own view, one mono channel) with
// every fan at `angle` and the simulation at `tick` (a snow scene is driven by the
// tick, a fan scene by the angles): the frames a node would show at two versions.
class CalibrationRenderer {
 public:
  explicit CalibrationRenderer(const RunSpec& spec)
      : context_(render::create_offscreen_context(spec.width, spec.height)),
        world_(render::load_scene(spec.scene, scene_options(spec))),
        pipe_(render::single_channel_pipe(spec.width, spec.height)),
        projector_(render::projector_for_view(world_.scene().view, spec.width, spec.height)) {}

  render::Image at(double angle, std::uint64_t tick) {
    render::SimulationInput input;
    input.tick = tick;
    for (const auto& pool : world_.data_pools()) {
      render::DataElements& elements = input.data[pool];
      for (const auto& fan : world_.scene().fans) {
        if (elements.size() <= fan.data_element) elements.resize(fan.data_element + 1);
        elements[fan.data_element] = {static_cast<float>(angle)};
      }
    }
    world_.step(input);
    return render::render_frame(*context_, world_, pipe_, std::span(&projector_, 1));
  }
  // The pool whose version the scene's simulation tick is, which the animator feeds.
  std::string primary_pool() const {
    const auto pools = world_.data_pools();
    return pools.empty() ? std::string("fan") : pools.front();
  }

 private:
  static render::SceneOptions scene_options(const RunSpec& spec) {
    render::SceneOptions o;
    o.grid_count = spec.grid_count;
    return o;
  }
  std::unique_ptr<render::OffscreenContext> context_;
  render::World world_;
  pools::PipeElement pipe_;
  pools::ProjectorElement projector_;
};

PixelClassifier calibrate(const RunSpec& spec, CalibrationRenderer& renderer) {
  const double step = kSpeedDegPerS / spec.update_hz;
  std::vector<double> counts(kCalibratedSteps, 0);
  constexpr int kBases = 8;
  for (int b = 0; b < kBases; ++b) {
    const double base = 360.0 * b / kBases + 3.0;
    const std::uint64_t base_tick = 100 + 50 * static_cast<std::uint64_t>(b);
    const render::Image first = renderer.at(base, base_tick);
    for (std::size_t k = 1; k <= kCalibratedSteps; ++k) {
      const render::Image later = renderer.at(base + step * static_cast<double>(k), base_tick + k);
      counts[k - 1] += static_cast<double>(render::pixel_difference(first, later)) / kBases;
    }
  }
  return PixelClassifier(counts);
}

// The mean of phases on a circle of `period` (a phase near 0 and one near the period
// are close, not far apart).
double circular_mean(const std::vector<double>& phases, double period) {
  if (phases.empty()) return 0;
  double x = 0, y = 0;
  for (const double p : phases) {
    x += std::cos(2 * M_PI * p / period);
    y += std::sin(2 * M_PI * p / period);
  }
  const double angle = std::atan2(y, x);
  return (angle < 0 ? angle + 2 * M_PI : angle) * period / (2 * M_PI);
}

std::string random_token() {
  std::random_device device;
  std::string token;
  for (int i = 0; i < 32; ++i) token += "0123456789abcdef"[device() % 16];
  return token;
}

std::string run_id() {
  static int counter = 0;
  return std::to_string(getpid()) + "-" + std::to_string(counter++);
}

// Waits until every node has presented a frame drawn from a real version.
std::vector<std::unique_ptr<node::FrameTapReader>> open_taps(const std::vector<std::string>& names,
                                                             std::vector<ChildProcess>& nodes) {
  std::vector<std::unique_ptr<node::FrameTapReader>> taps(names.size());
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (;;) {
      if (!nodes[i].running()) throw std::runtime_error("render node " + std::to_string(i) + " exited early");
      if (Clock::now() > deadline) throw std::runtime_error("render node " + std::to_string(i) + " showed no frame in 30 s");
      try {
        if (!taps[i]) taps[i] = std::make_unique<node::FrameTapReader>(names[i]);
        const auto frame = taps[i]->latest();
        if (frame && frame->info.version > 0) break;
      } catch (const std::runtime_error&) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  return taps;
}

}  // namespace

RunResult run_coherence(const RunSpec& spec) {
  std::filesystem::create_directories(spec.work_dir);
  CalibrationRenderer calibration(spec);
  const PixelClassifier classifier = calibrate(spec, calibration);
  const std::string id = run_id();

  const bool dds = spec.transport.transport == "dds";
  if (dds && spec.remote_server) {
    throw std::invalid_argument("a remote server run (Tests A, C) has no server to place over DDS");
  }
  std::optional<RemoteHost> remote;
  ServerSpec server_spec;
  // Barrier mode: a swap release comes once every member has drawn the frame; the
  // lead is only the release's way to the members.
  server_spec.extra_args = {"--barrier-present-lead-ms", std::to_string(spec.barrier_present_lead_ms)};
  server_spec.log_file = (spec.work_dir / "aquapoold.log").string();
  std::string token_file;
  if (spec.remote_server) {
    remote.emplace("aqp-coherence");
    server_spec.netns = remote->netns();
    server_spec.listen = remote->remote_address();
    token_file = (spec.work_dir / "token").string();
    std::ofstream(token_file) << random_token() << "\n";
    server_spec.extra_args.insert(server_spec.extra_args.end(), {"--token-file", token_file});
  }
  // Over DDS nothing may reach for aquapoold: the animator's process holds the pool.
  std::optional<ServerUnderTest> server;
  if (!dds) server.emplace(server_spec);
  auto transport = spec.transport;
  if (!token_file.empty()) transport.token_file = token_file;
  const auto transport_args =
      client::transport_args(transport, server ? server_spec.listen + ":" + std::to_string(server->port()) : "");

  ChildSpec animator;
  animator.program = executable_dir() + "/aquapool-animator";
  animator.args = {"--rate", std::to_string(spec.update_hz), "--objects",
                   std::to_string(spec.objects), "--speed", std::to_string(kSpeedDegPerS), "--pool",
                   calibration.primary_pool()};
  animator.args.insert(animator.args.end(), transport_args.begin(), transport_args.end());
  animator.netns = server_spec.netns;
  animator.log_file = (spec.work_dir / "animator.log").string();
  ChildProcess animator_process(animator);

  std::unique_ptr<ScreenGrabber> grabber;
  if (spec.grab_screen) grabber = std::make_unique<ScreenGrabber>(spec.nodes, spec.width, spec.height);
  std::vector<std::string> tap_names;
  std::vector<ChildProcess> nodes;
  for (std::uint32_t i = 0; i < spec.nodes; ++i) {
    tap_names.push_back(node::tap_name(id, std::to_string(i)));
    ChildSpec n;
    n.program = executable_dir() + "/aquapool-node";
    n.args = {"--scene", spec.scene.string(), "--sync",
              std::string(node::sync_mode_name(spec.mode)), "--size",
              std::to_string(spec.width) + "x" + std::to_string(spec.height), "--fps", std::to_string(spec.fps),
              "--tap", tap_names.back(), "--name", "bench-node-" + std::to_string(i), "--latency-budget-ms",
              std::to_string(spec.latency_budget_ms), "--barrier-members", std::to_string(spec.nodes),
              "--log-level", "warn"};
    if (spec.grid_count) n.args.insert(n.args.end(), {"--grid-count", std::to_string(*spec.grid_count)});
    n.args.insert(n.args.end(), {"--status-slot", std::to_string(i), "--clock", spec.clock});
    if (spec.windows || spec.grab_screen) {
      const auto x = static_cast<int>(i * spec.width);
      n.args.insert(n.args.end(), {"--present", "window", "--window-position", std::to_string(x), "0"});
    }
    if (spec.extra_draw_ms > 0 && i + 1 == spec.nodes) {
      n.args.insert(n.args.end(), {"--extra-draw-ms", std::to_string(spec.extra_draw_ms)});
    }
    n.args.insert(n.args.end(), transport_args.begin(), transport_args.end());
    n.log_file = (spec.work_dir / ("node-" + std::to_string(i) + ".log")).string();
    nodes.emplace_back(n);
  }
  const auto taps = open_taps(tap_names, nodes);
  // Clock sync and pacing settle; locked nodes agree on their grid from the status
  // the nodes publish once a second (and at once when what they need changes).
  std::this_thread::sleep_for(std::chrono::milliseconds(spec.mode == node::SyncMode::Locked ? 2000 : 500));

  RunResult result;
  result.steps_by_pixels.assign(kCalibratedSteps + 1, 0);
  result.steps_by_version.assign(kCalibratedSteps + 2, 0);
  std::vector<double> latency_ms;
  std::vector<std::optional<node::FrameInfo>> first(spec.nodes), last(spec.nodes);

  // The grabber captures the instant g a little later, so that every node had its
  // chance to present up to g (a camera filming genlocked displays).
  constexpr std::int64_t kCaptureMarginNs = 20'000'000;
  const auto period_ns = static_cast<std::int64_t>(1e9 / spec.grab_hz);
  const auto instants = stratified_instants(protocol::steady_now_ns(), period_ns, spec.grabs, spec.seed);
  const double frame_ns = 1e9 / spec.fps;
  std::vector<std::vector<double>> phases(spec.nodes);  // each node's present phase against node 0's
  std::vector<double> grid_periods, budgets, present_spreads;
  std::ofstream disagreements(spec.work_dir / "out-of-sync-grabs.txt");
  for (const std::int64_t instant : instants) {
    // The screen is read at the instant itself: a camera cannot look back.
    std::optional<bool> screen_differs;
    if (grabber) {
      sleep_until_ns(instant);
      const auto shots = grabber->grab();
      screen_differs = false;
      for (std::size_t i = 1; i < shots.size(); ++i) *screen_differs |= render::pixel_difference(shots[0], shots[i]) > 0;
    }
    sleep_until_ns(instant + kCaptureMarginNs);
    std::vector<node::TappedFrame> frames;
    for (std::uint32_t i = 0; i < spec.nodes; ++i) {
      auto frame = taps[i]->shown_at(instant);
      if (!frame) break;
      if (!first[i]) first[i] = frame->info;
      last[i] = frame->info;
      latency_ms.push_back(static_cast<double>(frame->info.present_time_ns - frame->info.commit_time_ns) / 1e6);
      frames.push_back(std::move(*frame));
    }
    if (frames.size() != spec.nodes) {
      result.missing += 1;
      const auto newest = taps[frames.size()]->latest();
      disagreements << "grab at " << instant << ": node " << frames.size() << " had no frame presented by then"
                    << (newest ? "; its newest was presented " + std::to_string(newest->info.present_time_ns - instant) +
                                     " ns after the instant"
                               : "; it had none")
                    << "\n";
      continue;
    }
    result.grabs += 1;
    for (std::uint32_t i = 0; i < spec.nodes; ++i) {
      phases[i].push_back(static_cast<double>(frames[i].info.present_time_ns - frames[0].info.present_time_ns));
    }
    const auto [earliest, latest] = std::minmax_element(frames.begin(), frames.end(), [](const auto& a, const auto& b) {
      return a.info.present_time_ns < b.info.present_time_ns;
    });
    // Barrier members number their frames alike; locked nodes count their own, so one
    // slot's frames are those presented within half a display period of node 0's.
    const bool one_frame = std::all_of(frames.begin(), frames.end(), [&](const auto& f) {
      return spec.mode == node::SyncMode::Barrier
                 ? f.info.frame == frames[0].info.frame
                 : std::abs(static_cast<double>(f.info.present_time_ns - frames[0].info.present_time_ns)) < frame_ns / 2;
    });
    if (spec.mode != node::SyncMode::Free && one_frame) {
      present_spreads.push_back(static_cast<double>(latest->info.present_time_ns - earliest->info.present_time_ns) / 1e3);
    }
    if (frames[0].info.grid_period_ns > 0) grid_periods.push_back(static_cast<double>(frames[0].info.grid_period_ns));
    if (frames[0].info.budget_ns > 0) budgets.push_back(static_cast<double>(frames[0].info.budget_ns) / 1e6);
    const render::Image reference = to_image(frames[0]);
    std::size_t worst_pixels = 0, worst_pixel_steps = 0, worst_version_steps = 0;
    for (std::uint32_t i = 1; i < spec.nodes; ++i) {
      const std::size_t d = render::pixel_difference(reference, to_image(frames[i]));
      if (d > worst_pixels) {
        worst_pixels = d;
        worst_pixel_steps = classifier.steps(d);
      }
      const auto a = frames[0].info.version, b = frames[i].info.version;
      worst_version_steps = std::max<std::size_t>(worst_version_steps, a > b ? a - b : b - a);
    }
    if (screen_differs) {
      result.screen_grabs += 1;
      result.screen_out_of_sync += *screen_differs ? 1u : 0u;
      result.screen_agrees_with_taps += *screen_differs == (worst_pixels > 0) ? 1u : 0u;
    }
    if (worst_pixels > 0) {
      result.out_of_sync += 1;
      // What each display showed at the instant, for reading a run afterwards.
      disagreements << "grab at " << instant << ":";
      for (const auto& f : frames) {
        disagreements << " [frame " << f.info.frame << " version " << f.info.version << " presented "
                      << f.info.present_time_ns - instant << " ns before, drawn " << f.info.present_time_ns - f.info.drawn_at_ns
                      << " ns before that, grid " << f.info.grid_period_ns << "]";
      }
      disagreements << "\n";
    }
    result.pixel_differences.push_back(worst_pixels);
    result.steps_by_pixels[std::min(worst_pixel_steps, kCalibratedSteps)] += 1;
    result.steps_by_version[std::min(worst_version_steps, kCalibratedSteps + 1)] += 1;
    if (worst_pixel_steps == worst_version_steps) result.classifier_agrees += 1;
  }
  std::sort(result.pixel_differences.rbegin(), result.pixel_differences.rend());
  if (spec.mode == node::SyncMode::Locked && !grid_periods.empty()) result.grid_hz = 1e9 / summarize(grid_periods).p50;
  if (!budgets.empty()) result.budget_ms = summarize(budgets).p50;
  if (!present_spreads.empty()) result.present_spread_us = summarize(present_spreads);
  if (spec.mode == node::SyncMode::Free) {
    std::vector<double> node_phases;
    for (const auto& p : phases) node_phases.push_back(circular_mean(p, frame_ns));
    result.model_expected = free_mode_expected(node_phases, frame_ns, 1e9 / spec.update_hz) * result.grabs;
  }
  result.commit_to_present_ms = summarize(latency_ms);
  result.min_node_fps = 1e9;
  for (std::uint32_t i = 0; i < spec.nodes; ++i) {
    double fps = 0;
    if (first[i] && last[i] && last[i]->present_time_ns > first[i]->present_time_ns) {
      fps = static_cast<double>(last[i]->frame - first[i]->frame) * 1e9 /
            static_cast<double>(last[i]->present_time_ns - first[i]->present_time_ns);
    }
    result.min_node_fps = std::min(result.min_node_fps, fps);
  }
  for (auto& n : nodes) n.stop();
  animator_process.stop();
  return result;
}

}  // namespace aquapool::bench::coherence
