#pragma once
// One render node: follows one display's pipe element and its projectors, keeps the
// scene's data pools, and draws frames paced to its refresh rate in the chosen sync
// mode, presenting each to the frame tap (and, every so often, to a PNG). It
// publishes its frame times and state to the node-status pool (node_status.hpp).

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "client/client.hpp"
#include "node/head_tracking.hpp"
#include "node/sync_mode.hpp"
#include "render/gl_context.hpp"
#include "render/window_context.hpp"

namespace aquapool::node {

// Where a node's frames go: off screen (the frame tap only), a window, or fullscreen
// on the X server's primary monitor (docs/DISPLAYS.md).
enum class Presentation { Offscreen, Window, Fullscreen };

struct NodeOptions {
  client::ClientOptions client;
  std::filesystem::path scene;
  render::GlBackend gl = render::GlBackend::OsMesa;  // off screen
  Presentation present = Presentation::Offscreen;
  std::optional<std::pair<int, int>> window_position;  // window: its top-left on the screen
  unsigned swap_group = 0;  // window: > 0 joins this hardware swap group (GLX_NV_swap_group)
  std::optional<std::uint32_t> grid_count;  // overrides the scene's fan_grid count
  std::uint32_t display = 0;                // element of the pipe pool this node shows
  std::string pipe_pool = "pipes";          // absent on the server, or empty: the scene's default view
  std::string projector_pool = "projectors";
  std::uint32_t width = 800, height = 600;  // used when there is no pipe pool
  SyncMode sync = SyncMode::Free;
  double fps = 60;
  std::chrono::milliseconds latency_budget{50};  // D of locked mode
  std::string barrier_group = "frame";
  std::uint32_t barrier_members = 2;
  std::chrono::milliseconds barrier_timeout{1000};
  HeadTrackingOptions tracking;             // used when the display's projectors name sensors
  std::string tap;                          // frame tap name; empty: none
  std::filesystem::path out_dir;            // PNGs; empty: none
  std::uint32_t out_every = 60;             // write every n-th frame as PNG
  std::optional<std::uint32_t> status_slot;  // element of the node-status pool; default: display
  std::optional<std::chrono::nanoseconds> free_phase;  // free mode's start phase; default: random
  std::chrono::milliseconds extra_draw{0};  // added to every draw, as a slower machine would take
  // Checkpoints of a stateful scene (node/checkpoint_keeper.hpp): the pool (unset: the
  // scene's default, "": none) and the ticks between this node's writes (0: none).
  std::optional<std::string> checkpoint_pool;
  std::uint64_t checkpoint_every = 0;
  std::uint64_t frames = 0;                 // stop after this many (0: until stopped)
  double seconds = 0;                       // stop after this long (0: until stopped)
};

// Runs until the frame or time limit, or until `stop` becomes true. Returns the
// number of frames presented. Throws on a bad scene, a server error or a GL error.
std::uint64_t run_render_node(const NodeOptions& options, const std::atomic<bool>& stop);

}  // namespace aquapool::node
