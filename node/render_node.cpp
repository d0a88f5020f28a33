#include "node/render_node.hpp"

#include <algorithm>
#include <atomic>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <thread>

#include <spdlog/spdlog.h>

#include "node/barrier_scheduler.hpp"
#include "node/checkpoint_keeper.hpp"
#include "node/frame_tap.hpp"
#include "node/duration_window.hpp"
#include "node/grid_keeper.hpp"
#include "node/free_scheduler.hpp"
#include "node/locked_grid.hpp"
#include "node/locked_scheduler.hpp"
#include "node/node_status.hpp"
#include "node/state_history.hpp"
#include "node/status_publisher.hpp"
#include "pools/elements.hpp"
#include "render/gl_context.hpp"
#include "render/renderer.hpp"
#include "render/scene_file.hpp"
#include "render/view.hpp"
#include "render/world.hpp"

namespace aquapool::node {
namespace {

using Clock = std::chrono::steady_clock;
using protocol::ErrorCode;
using protocol::ProtocolError;

std::int64_t local_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

void sleep_until_local(std::int64_t local_ns) {
  const std::int64_t wait = local_ns - local_now_ns();
  if (wait > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
}

// A data pool the animator may not have allocated yet: wait for it, boundedly — 30 s,
// or the node's whole run if that is shorter.
client::PoolHandle attach_when_present(client::Client& client, const std::string& name, double run_seconds,
                                       const std::atomic<bool>& stop) {
  constexpr double kMaxWaitSeconds = 30;
  const double wait_seconds = run_seconds > 0 ? std::min(run_seconds, kMaxWaitSeconds) : kMaxWaitSeconds;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(wait_seconds));
  for (;;) {
    try {
      return client.attach(name);
    } catch (const ProtocolError& e) {
      if (e.code() != ErrorCode::UnknownPool || Clock::now() > deadline || stop) throw;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

PoolVersionPtr version_of(const pools::Pool& state) {
  auto v = std::make_shared<PoolVersion>();
  v->version = state.version();
  v->commit_time_ns = state.commit_time_ns();
  v->present_at_ns = state.present_at_ns();
  v->elements.reserve(state.element_count());
  for (std::uint32_t i = 0; i < state.element_count(); ++i) v->elements.push_back(pools::decode_floats(state.element(i)));
  return v;
}

// The display this node shows: from the pipe and projector pools when the server has
// them, else the scene's default view at the requested size. An empty pipe pool name
// skips the look: over DDS an absent pool costs the request timeout to find absent.
class DisplaySource {
 public:
  DisplaySource(client::Client& client, const NodeOptions& o, const render::Scene& scene) : options_(o) {
    if (o.pipe_pool.empty()) {
      use_scene_view(o, scene);
      return;
    }
    try {
      const auto pipes = client.attach(o.pipe_pool);
      const auto projectors = client.attach(o.projector_pool);
      client.subscribe(pipes);
      client.subscribe(projectors);
      pipes_.emplace(client.reader(pipes));
      projectors_.emplace(client.reader(projectors));
      spdlog::info("node: display {} of pool '{}'", o.display, o.pipe_pool);
    } catch (const ProtocolError& e) {
      if (e.code() != ErrorCode::UnknownPool) throw;
      spdlog::info("node: no '{}' pool to attach", o.pipe_pool);
      use_scene_view(o, scene);
    }
  }

  pools::PipeElement pipe() {
    if (!pipes_) return default_pipe_;
    return pools::decode_pipe(pipes_->acquire().element(options_.display));
  }

  std::vector<pools::ProjectorElement> projectors() {
    if (!projectors_) return default_projectors_;
    const pools::Pool& pool = projectors_->acquire();
    std::vector<pools::ProjectorElement> out;
    for (std::uint32_t i = 0; i < pool.element_count(); ++i) out.push_back(pools::decode_projector(pool.element(i)));
    return out;
  }

 private:
  const NodeOptions& options_;
  std::optional<client::ReplicaReader> pipes_, projectors_;

  void use_scene_view(const NodeOptions& o, const render::Scene& scene) {
    default_pipe_ = render::single_channel_pipe(o.width, o.height);
    default_projectors_.push_back(render::projector_for_view(scene.view, o.width, o.height));
    spdlog::info("node: the scene's view at {}x{}", o.width, o.height);
  }
  pools::PipeElement default_pipe_;
  std::vector<pools::ProjectorElement> default_projectors_;
};

// How late the updates arrive here: from a version's present_at stamp to its arrival
// (server clock). Filled on the event thread, read by the render thread.
class UpdateLag {
 public:
  void add(std::int64_t now_ns, std::int64_t lag_ns) {
    std::lock_guard lock(mutex_);
    window_.add(now_ns, std::max<std::int64_t>(lag_ns, 0));
  }
  // The longest of the last second: a version that arrives after the frame that
  // should draw it makes that display disagree, so the tail is what counts.
  std::int64_t max_ns() const {
    std::lock_guard lock(mutex_);
    return window_.max_ns();
  }

 private:
  mutable std::mutex mutex_;
  DurationWindow window_;
};

// The steady clock and the Client's estimate of the server's.
class SteadyFrameClock : public FrameClock {
 public:
  explicit SteadyFrameClock(const client::Client& client) : client_(client) {}
  std::int64_t local_now_ns() const override { return aquapool::node::local_now_ns(); }
  std::int64_t server_offset_ns() const override { return client_.clock_estimate().offset_ns; }
  void sleep_until_local(std::int64_t local_ns) override { aquapool::node::sleep_until_local(local_ns); }

 private:
  const client::Client& client_;
};

std::int64_t random_phase_ns(std::int64_t period_ns) {
  std::random_device device;
  return std::uniform_int_distribution<std::int64_t>(0, period_ns - 1)(device);
}

// A server whose roles do not let nodes write the node-status and node-grid pools
// costs the node its status and locked mode its common grid (it stays at the
// display's own), not its frames.
struct StatusOut {
  std::unique_ptr<GridKeeper> keeper;  // locked mode only
  std::unique_ptr<StatusPublisher> publisher;
};

StatusOut publish_status(client::Client& client, std::uint32_t slot, const std::shared_ptr<LockedGrid>& grid) {
  StatusOut out;
  try {
    if (grid) out.keeper = std::make_unique<GridKeeper>(client, grid, slot);
    GridKeeper* keeper = out.keeper.get();
    out.publisher = std::make_unique<StatusPublisher>(client, slot, [keeper] {
      if (keeper) keeper->plan_if_leading();
    });
  } catch (const ProtocolError& e) {
    spdlog::warn("node: no node status published ({}); locked mode stays on the display's own grid", e.what());
    out = {};
  }
  return out;
}

std::unique_ptr<FrameScheduler> make_scheduler(const NodeOptions& o, FrameClock& clock, client::Client& client,
                                               const StateHistory* primary, const std::shared_ptr<LockedGrid>& grid) {
  const auto period_ns = static_cast<std::int64_t>(1e9 / o.fps);
  switch (o.sync) {
    case SyncMode::Free:
      return std::make_unique<FreeScheduler>(clock, period_ns,
                                             o.free_phase ? o.free_phase->count() % period_ns : random_phase_ns(period_ns));
    case SyncMode::Locked:
      return std::make_unique<LockedScheduler>(clock, *grid);
    case SyncMode::Barrier: {
      BarrierSettings settings{o.barrier_group, o.barrier_members, o.barrier_timeout, period_ns};
      auto meet = [&client](const protocol::BarrierArrive& a, std::chrono::milliseconds timeout) {
        return client.barrier(a.group, a.frame, a.version, a.expected, timeout);
      };
      return std::make_unique<BarrierScheduler>(clock, primary, meet, settings);
    }
  }
  throw std::logic_error("unknown sync mode");
}

}  // namespace

std::uint64_t run_render_node(const NodeOptions& o, const std::atomic<bool>& stop) {
  render::SceneOptions scene_options;
  scene_options.grid_count = o.grid_count;
  render::World world(render::load_scene(o.scene, scene_options));
  client::Client client(o.client);
  DisplaySource display(client, o, world.scene());
  HeadTracking heads(client, o.tracking, display.projectors());

  const std::vector<std::string> pool_names = world.data_pools();
  // Shared with the update callbacks, which the Client may run until it is destroyed
  // (after these locals, as it was made before them).
  std::map<std::string, std::shared_ptr<StateHistory>> histories;
  auto lag = std::make_shared<UpdateLag>();  // of the scene's first pool, the one the modes pick from
  for (const auto& name : pool_names) {
    auto& history = histories[name];
    history = std::make_shared<StateHistory>();
    const auto handle = attach_when_present(client, name, o.seconds, stop);
    const bool primary_pool = name == pool_names.front();
    client.subscribe(handle, [h = history, lag, primary_pool, &client](const pools::Pool& state,
                                                                         const protocol::Update& update) {
      h->push(version_of(state));
      if (primary_pool && update.commits > 0 && state.present_at_ns() != 0) {
        const std::int64_t now = client.server_now_ns();
        lag->add(now, now - state.present_at_ns());
      }
    });
  }
  StateHistory* primary = pool_names.empty() ? nullptr : histories.at(pool_names.front()).get();
  CheckpointKeeper checkpoints(client,
                               {.pool = o.checkpoint_pool.value_or(default_checkpoint_pool(world.scene().name)),
                                .every = o.checkpoint_every},
                               world);
  if (primary) {
    const auto newest = primary->newest();
    checkpoints.restore(world, newest ? newest->version : 0);
  }

  auto first_pipe = display.pipe();
  // A window shows the frame; off screen, "presenting" is the time stamp in the tap.
  std::unique_ptr<render::OffscreenContext> context;
  render::WindowContext* window = nullptr;
  if (o.present == Presentation::Offscreen) {
    context = render::create_offscreen_context(first_pipe.width, first_pipe.height, o.gl);
  } else {
    auto opened = render::WindowContext::open(
        first_pipe.width, first_pipe.height,
        {.title = "aquapool " + o.client.client_name,
         .fullscreen = o.present == Presentation::Fullscreen,
         .position = o.window_position,
         .swap_group = o.swap_group});
    window = opened.get();
    spdlog::info("node: a window{}; frames are stamped {}",
                 o.swap_group > 0 ? " in swap group " + std::to_string(o.swap_group) : std::string(),
                 render::describe(window->present_stamp()));
    context = std::move(opened);
  }
  std::unique_ptr<FrameTapWriter> tap;
  std::uint32_t tap_width = first_pipe.width, tap_height = first_pipe.height;
  // The ring holds 250 ms of frames, so a grabber reading late still finds the one a
  // display showed at its instant.
  const auto tap_slots = static_cast<std::uint32_t>(std::clamp(o.fps / 4.0, 4.0, 64.0));
  if (!o.tap.empty()) tap = std::make_unique<FrameTapWriter>(o.tap, tap_width, tap_height, tap_slots);
  if (!o.out_dir.empty()) std::filesystem::create_directories(o.out_dir);

  const auto period_ns = static_cast<std::int64_t>(1e9 / o.fps);
  SteadyFrameClock clock(client);
  DurationWindow frame_times;  // from when each frame was due to start to its draw's end
  std::shared_ptr<LockedGrid> grid;
  if (o.sync == SyncMode::Locked) {
    const auto budget_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(o.latency_budget).count();
    GridRule rule;
    rule.fps = o.fps;
    rule.budget_ns = budget_ns;
    grid = std::make_shared<LockedGrid>(rule);
  }
  const auto status_out = publish_status(client, o.status_slot.value_or(o.display), grid);
  const auto scheduler = make_scheduler(o, clock, client, primary, grid);

  const std::int64_t start_local = local_now_ns();
  const std::int64_t end_local = o.seconds > 0 ? start_local + static_cast<std::int64_t>(o.seconds * 1e9) : 0;
  NodeStatus status;
  status.sync = o.sync;
  std::deque<std::int64_t> recent_presents;  // the last second's, for the status's fps
  std::int64_t last_draw_ns = 0;
  std::uint64_t presented = 0;
  for (; !stop && (o.frames == 0 || presented < o.frames) && (end_local == 0 || local_now_ns() < end_local) &&
         !(window && window->close_requested());
       ++presented) {
    const FramePlan plan = scheduler->begin_frame();
    PoolVersionPtr drawn;
    if (primary) {
      drawn = plan.pick.from(*primary);
      // A member that rejoined may no longer hold the version the group shows.
      if (!drawn && plan.pick.rule == StatePick::Rule::AtVersion) drawn = primary->newest();
    }
    tracking::SensorVersionPtr sensors;
    switch (plan.pick.rule) {
      case StatePick::Rule::Newest:
        sensors = heads.newest();
        break;
      case StatePick::Rule::StampedBefore:
        sensors = heads.stamped_before(plan.pick.stamp_limit_ns);
        break;
      case StatePick::Rule::AtVersion:
        // The heads meet at a barrier of their own: the sensor pool changes at another
        // rate than the data, and the members must draw the same sample.
        if (heads.active()) {
          sensors = heads.agreed(o.barrier_group + "-sensors", plan.frame, o.barrier_members, o.barrier_timeout);
        }
        break;
    }

    render::SimulationInput input;
    if (drawn) input.tick = drawn->version;
    for (const auto& [name, history] : histories) {
      const auto version = history.get() == primary ? drawn : history->newest();
      if (version) input.data[name] = version->elements;
    }
    const std::int64_t draw_start = local_now_ns();
    world.step(input);
    checkpoints.after_step(world);
    // Heads are predicted to when this frame is shown: its slot when it has one, else
    // one draw time from now.
    const std::int64_t present_server =
        plan.present_server_ns != 0 ? plan.present_server_ns : client.server_now_ns() + last_draw_ns;
    const auto pipe = display.pipe();
    const auto tracked = heads.apply(sensors, pipe, display.projectors(), present_server);
    const render::Image image = render::render_frame(*context, world, tracked.view.pipe, tracked.view.projectors);
    if (o.extra_draw.count() > 0) std::this_thread::sleep_for(o.extra_draw);
    const std::int64_t drawn_at = local_now_ns();
    last_draw_ns = drawn_at - draw_start;
    frame_times.add(drawn_at, drawn_at - plan.start_local_ns);

    // Off screen, a frame ready before its scheduled present is shown exactly then, as
    // a display swaps on its vertical blank whenever this process wakes up; a late one
    // is shown when it is ready (a missed swap). A window is swapped at the scheduled
    // time (slept for) or at once when late, and its frame is shown when the swap
    // returned. Without a schedule a frame is shown when drawn.
    const std::int64_t scheduled = scheduler->end_frame(plan);
    const std::int64_t now = local_now_ns();
    if (scheduled != 0 && now > scheduled) {
      ++status.missed_presents;
      spdlog::debug("node: frame {} shown {:.1f} ms after its present time (drawn in {:.1f} ms, p95 {:.1f}, grid {:.1f} ms)", plan.frame,
                   static_cast<double>(now - scheduled) / 1e6, static_cast<double>(last_draw_ns) / 1e6,
                   static_cast<double>(frame_times.p95_ns()) / 1e6, static_cast<double>(plan.grid_period_ns) / 1e6);
    }
    FrameInfo info;
    info.frame = plan.frame;
    if (window) {
      if (scheduled > now) sleep_until_local(scheduled);
      const auto stamped_by = window->present_stamp();
      info.present_time_ns = window->swap();
      if (window->present_stamp() != stamped_by) {
        spdlog::warn("node: the driver's vertical-blank time is not on CLOCK_MONOTONIC; frames are stamped {} from now on",
                     render::describe(window->present_stamp()));
      }
    } else {
      info.present_time_ns = std::max(scheduled, now);
    }
    info.drawn_at_ns = drawn_at;
    info.grid_period_ns = plan.grid_period_ns;
    info.budget_ns = plan.budget_ns;
    info.version = drawn ? drawn->version : 0;
    info.tick = input.tick;
    info.commit_time_ns = drawn ? drawn->commit_time_ns : 0;
    info.sensor_time_ns = tracked.sensor_time_ns;
    info.sensor_version = sensors ? sensors->version : 0;
    if (pipe.channel_count > 0) info.eye = tracked.view.projectors.at(pipe.channels[0].projector).eye;
    if (tap && (image.width() != tap_width || image.height() != tap_height)) {
      tap_width = image.width();  // the pipe element changed the display's size
      tap_height = image.height();
      tap = std::make_unique<FrameTapWriter>(o.tap, tap_width, tap_height, tap_slots);
    }
    if (tap) tap->present(info, image.bytes().data());
    if (!o.out_dir.empty() && presented % o.out_every == 0) {
      render::write_png(image, o.out_dir / ("frame-" + std::to_string(plan.frame) + ".png"));
    }

    recent_presents.push_back(info.present_time_ns);
    while (recent_presents.front() <= info.present_time_ns - 1'000'000'000) recent_presents.pop_front();
    status.frames = presented + 1;
    status.drawn_version = info.version;
    status.frame_time_p95_ns = frame_times.p95_ns();
    status.fps = static_cast<float>(recent_presents.size());
    status.grid_multiple =
        grid_multiple_for(status.frame_time_p95_ns, frame_times.max_ns(), period_ns, status.grid_multiple);
    status.update_lag_max_ns = lag->max_ns();
    status.lag_multiple = needed_multiple(status.update_lag_max_ns, period_ns, status.lag_multiple);
    if (status_out.publisher) status_out.publisher->update(status);
    if (scheduled != 0) sleep_until_local(scheduled);  // the next frame starts after this swap
  }
  return presented;
}

}  // namespace aquapool::node
