#include "node/render_node.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <map>
#include <thread>

#include <spdlog/spdlog.h>

#include "node/frame_tap.hpp"
#include "node/state_history.hpp"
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

// Server-clock time to this host's clock, with the client's current offset estimate.
std::int64_t to_local(const client::Client& client, std::int64_t server_ns) {
  return server_ns - (client.server_now_ns() - local_now_ns());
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

// What a frame draws and when it is shown.
struct FramePlan {
  PoolVersionPtr primary;           // the scene's first data pool at the chosen version
  tracking::SensorVersionPtr sensors;  // the sensor pool at the chosen version (head tracking)
  std::int64_t present_local_ns = 0;  // 0: as soon as drawn
};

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
  for (const auto& name : pool_names) {
    auto& history = histories[name];
    history = std::make_shared<StateHistory>();
    const auto handle = attach_when_present(client, name, o.seconds, stop);
    client.subscribe(handle, [h = history](const pools::Pool& state, const protocol::Update&) {
      h->push(version_of(state));
    });
  }
  StateHistory* primary = pool_names.empty() ? nullptr : histories.at(pool_names.front()).get();

  auto first_pipe = display.pipe();
  auto context = render::create_offscreen_context(first_pipe.width, first_pipe.height);
  std::unique_ptr<FrameTapWriter> tap;
  std::uint32_t tap_width = first_pipe.width, tap_height = first_pipe.height;
  // The ring holds 250 ms of frames, so a grabber reading late still finds the one a
  // display showed at its instant.
  const auto tap_slots = static_cast<std::uint32_t>(std::clamp(o.fps / 4.0, 4.0, 64.0));
  if (!o.tap.empty()) tap = std::make_unique<FrameTapWriter>(o.tap, tap_width, tap_height, tap_slots);
  if (!o.out_dir.empty()) std::filesystem::create_directories(o.out_dir);

  const auto period_ns = static_cast<std::int64_t>(1e9 / o.fps);
  const auto budget_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(o.latency_budget).count();
  const std::int64_t start_local = local_now_ns();
  const std::int64_t end_local = o.seconds > 0 ? start_local + static_cast<std::int64_t>(o.seconds * 1e9) : 0;
  std::int64_t next_local = start_local;

  std::array<std::int64_t, 16> frame_times{};  // the last frames' draw times, for locked mode's lead
  std::int64_t slowest_recent_frame_ns = 0;
  std::int64_t last_draw_ns = 0;
  std::uint64_t frame = 0;
  for (; !stop && (o.frames == 0 || frame < o.frames) && (end_local == 0 || local_now_ns() < end_local); ++frame) {
    FramePlan plan;
    switch (o.sync) {
      case SyncMode::Free:
        sleep_until_local(next_local);
        next_local += period_ns;
        if (primary) plan.primary = primary->newest();
        plan.sensors = heads.newest();
        break;
      case SyncMode::Locked: {
        // Frames sit on a grid of the server clock. The state for T is known D before
        // T, so the node may draw well ahead: twice its slowest recent frame, at least
        // half a period, at most D/2 (the rest of D is the updates' time to arrive).
        const std::int64_t lead = std::clamp(2 * slowest_recent_frame_ns, period_ns / 2, std::max(budget_ns / 2, period_ns / 2));
        const std::int64_t present_server = ((client.server_now_ns() + lead) / period_ns + 1) * period_ns;
        sleep_until_local(to_local(client, present_server - lead));
        if (primary) plan.primary = primary->newest_stamped_before(present_server - budget_ns);
        plan.sensors = heads.stamped_before(present_server - budget_ns);
        plan.present_local_ns = to_local(client, present_server);
        break;
      }
      case SyncMode::Barrier: {
        sleep_until_local(next_local);
        next_local += period_ns;
        const auto held = primary ? primary->newest() : nullptr;
        const auto release = client.barrier(o.barrier_group, frame, held ? held->version : 0, o.barrier_members,
                                            o.barrier_timeout);
        if (!release) {
          spdlog::warn("node: barrier '{}' frame {} not released in time", o.barrier_group, frame);
          if (primary) plan.primary = held;
        } else {
          if (primary) plan.primary = primary->at_version(release->version);
          if (release->present_at_ns != 0) plan.present_local_ns = to_local(client, release->present_at_ns);
          // A node that (re)joins a running group is told the group's frame and
          // takes up its numbering, so that its next arrival meets the others.
          frame = std::max(frame, release->frame);
        }
        // The heads meet at a barrier of their own: the sensor pool changes at another
        // rate than the data, and the members must draw the same sample.
        if (heads.active()) {
          plan.sensors = heads.agreed(o.barrier_group + "-sensors", frame, o.barrier_members, o.barrier_timeout);
        }
        break;
      }
    }

    render::SimulationInput input;
    if (plan.primary) input.tick = plan.primary->version;
    for (const auto& [name, history] : histories) {
      const auto version = history.get() == primary ? plan.primary : history->newest();
      if (version) input.data[name] = version->elements;
    }
    const std::int64_t draw_start = local_now_ns();
    world.step(input);
    // Heads are predicted to when this frame is shown; free mode shows it one draw time from now.
    const std::int64_t present_server = plan.present_local_ns != 0
                                            ? client.server_now_ns() + (plan.present_local_ns - local_now_ns())
                                            : client.server_now_ns() + last_draw_ns;
    const auto pipe = display.pipe();
    const auto tracked = heads.apply(plan.sensors, pipe, display.projectors(), present_server);
    const render::Image image = render::render_frame(*context, world, tracked.view.pipe, tracked.view.projectors);
    last_draw_ns = local_now_ns() - draw_start;
    frame_times[frame % frame_times.size()] = last_draw_ns;
    slowest_recent_frame_ns = *std::max_element(frame_times.begin(), frame_times.end());

    FrameInfo info;
    info.frame = frame;
    // A frame ready before its scheduled present is shown exactly then, as a display
    // swaps on its vertical blank whenever this process wakes up; a late one is shown
    // when it is ready (a missed swap). Free mode has no schedule: shown when drawn.
    info.present_time_ns = std::max(plan.present_local_ns, local_now_ns());
    info.version = plan.primary ? plan.primary->version : 0;
    info.tick = input.tick;
    info.commit_time_ns = plan.primary ? plan.primary->commit_time_ns : 0;
    info.sensor_time_ns = tracked.sensor_time_ns;
    info.sensor_version = plan.sensors ? plan.sensors->version : 0;
    if (pipe.channel_count > 0) info.eye = tracked.view.projectors.at(pipe.channels[0].projector).eye;
    if (tap && (image.width() != tap_width || image.height() != tap_height)) {
      tap_width = image.width();  // the pipe element changed the display's size
      tap_height = image.height();
      tap = std::make_unique<FrameTapWriter>(o.tap, tap_width, tap_height, tap_slots);
    }
    if (tap) tap->present(info, image.bytes().data());
    if (!o.out_dir.empty() && frame % o.out_every == 0) {
      render::write_png(image, o.out_dir / ("frame-" + std::to_string(frame) + ".png"));
    }
    if (plan.present_local_ns != 0) sleep_until_local(plan.present_local_ns);  // the next frame starts after this swap
  }
  return frame;
}

}  // namespace aquapool::node
