// aquapool-node: one render node per display. Subscribes to the pools, draws the
// scene off-screen with OSMesa and presents every frame to a frame tap.

#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "client/stop_signal.hpp"
#include "client/transport_cli.hpp"
#include "node/render_node.hpp"

int main(int argc, char** argv) {
  using namespace aquapool;
  CLI::App app{"aquapool-node: renders one display of the shared world"};
  node::NodeOptions o;
  client::TransportFlags transport;
  std::string sync = "free";
  std::string size = "800x600";
  std::string name;
  std::uint32_t grid_count = 0;
  int budget_ms = 50;
  int barrier_timeout_ms = 1000;
  std::string log_level = "info";
  std::string prediction = "none";
  int stale_ms = 500;
  std::string clock = "auto";
  std::string gl = "osmesa";
  std::string present = "offscreen";
  std::vector<int> window_position;
  client::add_transport_options(app, transport);
  app.add_option("--name", name, "client name (default: node-<display>)");
  app.add_option("--display", o.display, "element of the pipe pool this node shows")->capture_default_str();
  app.add_option("--pipe-pool", o.pipe_pool, "pipe pool (\"\": the scene's view at --size, without looking)")
      ->capture_default_str();
  app.add_option("--projector-pool", o.projector_pool, "projector pool")->capture_default_str();
  app.add_option("--scene", o.scene, "scene file (JSON)")->required()->check(CLI::ExistingFile);
  app.add_option("--grid-count", grid_count, "override the scene's fan_grid count");
  app.add_option("--sync", sync, "free | locked | barrier")->check(CLI::IsMember({"free", "locked", "barrier"}))
      ->capture_default_str();
  app.add_option("--size", size, "WIDTHxHEIGHT when the server has no pipe pool")->capture_default_str();
  app.add_option("--fps", o.fps, "refresh rate the node paces itself to")->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  app.add_option("--latency-budget-ms", budget_ms, "locked mode: D, how old the drawn state may be")
      ->check(CLI::Range(0, 10000))->capture_default_str();
  app.add_option("--barrier-group", o.barrier_group, "barrier mode: the group's name")->capture_default_str();
  app.add_option("--barrier-members", o.barrier_members, "barrier mode: nodes in the group")
      ->check(CLI::Range(1u, 1000u))->capture_default_str();
  app.add_option("--barrier-timeout-ms", barrier_timeout_ms, "barrier mode: how long to wait for a release")
      ->check(CLI::Range(1, 60000))->capture_default_str();
  app.add_option("--sensor-pool", o.tracking.sensor_pool, "head tracking: the sensor pool bound projectors name")
      ->capture_default_str();
  app.add_option("--prediction", prediction, "head tracking: none | velocity | acceleration")
      ->check(CLI::IsMember({"none", "velocity", "acceleration"}))->capture_default_str();
  app.add_option("--sensor-stale-ms", stale_ms, "head tracking: report a sensor silent this long as stale")
      ->check(CLI::Range(1, 600000))->capture_default_str();
  app.add_option("--gl", gl, "osmesa | egl (a GPU through EGL's device platform, else Mesa's surfaceless)")
      ->check(CLI::IsMember({"osmesa", "egl"}))->capture_default_str();
  app.add_option("--present", present, "offscreen (the frame tap only) | window | fullscreen (an X11 window, GLFW)")
      ->check(CLI::IsMember({"offscreen", "window", "fullscreen"}))->capture_default_str();
  app.add_option("--window-position", window_position, "window: X Y of its top-left corner on the screen")
      ->expected(2);
  app.add_option("--swap-group", o.swap_group,
                 "window: join this hardware swap group and its barrier (GLX_NV_swap_group; 0: none)")
      ->capture_default_str();
  app.add_option("--clock", clock,
                 "auto: a server on this host's clock is at offset 0 | estimate: always from pings, as across hosts")
      ->check(CLI::IsMember({"auto", "estimate"}))->capture_default_str();
  std::uint32_t status_slot = 0;
  auto* status_slot_option = app.add_option("--status-slot", status_slot,
                                            "element of the node-status pool this node writes (default: --display)");
  double free_phase_ms = 0;
  auto* free_phase_option = app.add_option("--free-phase-ms", free_phase_ms,
                                           "free mode: start phase within a frame period (default: random)")
                                ->check(CLI::Range(0.0, 1000.0));
  int extra_draw_ms = 0;
  app.add_option("--extra-draw-ms", extra_draw_ms, "added to every draw, as a slower machine would take (tests, benches)")
      ->check(CLI::Range(0, 10000))->capture_default_str();
  std::string checkpoint_pool;
  auto* checkpoint_pool_option = app.add_option(
      "--checkpoint-pool", checkpoint_pool,
      "stateful scenes (snow): pool of the checkpoint loaded on start and written (default: checkpoint.<scene name>; "
      "\"\": none)");
  app.add_option("--checkpoint-every", o.checkpoint_every,
                 "stateful scenes: write a checkpoint every N ticks (0: never; give it to one node of a room)")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{100'000'000}))->capture_default_str();
  app.add_option("--tap", o.tap, "frame tap (POSIX shared memory) name");
  app.add_option("--out", o.out_dir, "directory for PNG frames");
  app.add_option("--out-every", o.out_every, "write every n-th frame as PNG")->check(CLI::Range(1u, 1000000u))
      ->capture_default_str();
  app.add_option("--frames", o.frames, "stop after this many frames (0: run until SIGTERM)")->capture_default_str();
  app.add_option("--seconds", o.seconds, "stop after this long (0: run until SIGTERM)")->capture_default_str();
  app.add_option("--log-level", log_level, "trace | debug | info | warn | error")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  spdlog::set_level(spdlog::level::from_str(log_level));
  client::stop_on_signals();
  try {
    unsigned w = 0, h = 0;
    char x = 0;
    std::istringstream size_stream(size);
    if (!(size_stream >> w >> x >> h) || x != 'x' || w == 0 || h == 0 || w > 8192 || h > 8192) {
      throw std::invalid_argument("--size wants WIDTHxHEIGHT within 1..8192, got '" + size + "'");
    }
    o.width = w;
    o.height = h;
    o.sync = *node::sync_mode_from_name(sync);
    o.gl = *render::gl_backend_from_name(gl);
    o.present = present == "window"       ? node::Presentation::Window
                : present == "fullscreen" ? node::Presentation::Fullscreen
                                          : node::Presentation::Offscreen;
    if (o.swap_group > 0 && o.present == node::Presentation::Offscreen) {
      throw std::invalid_argument("--swap-group " + std::to_string(o.swap_group) +
                                  " needs --present window or fullscreen: a swap group swaps a window");
    }
    if (window_position.size() == 2) o.window_position = std::pair{window_position[0], window_position[1]};
    if (grid_count > 0) o.grid_count = grid_count;
    o.latency_budget = std::chrono::milliseconds(budget_ms);
    if (*status_slot_option) o.status_slot = status_slot;
    if (*checkpoint_pool_option) o.checkpoint_pool = checkpoint_pool;
    if (*free_phase_option) {
      o.free_phase = std::chrono::nanoseconds(static_cast<std::int64_t>(free_phase_ms * 1e6));
    }
    o.extra_draw = std::chrono::milliseconds(extra_draw_ms);
    o.barrier_timeout = std::chrono::milliseconds(barrier_timeout_ms);
    o.tracking.prediction = *tracking::prediction_from_name(prediction);
    o.tracking.stale_after = std::chrono::milliseconds(stale_ms);
    if (o.present != node::Presentation::Offscreen) render::WindowContext::connect_display();
    o.client = client::client_options(transport);
    o.client.client_name = name.empty() ? "node-" + std::to_string(o.display) : name;
    o.client.role = "node";
    o.client.clock_mode = clock == "auto" ? client::ClockMode::Auto : client::ClockMode::Estimate;
    const auto frames = node::run_render_node(o, client::stop_requested);
    spdlog::info("node: {} frames presented", frames);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "aquapool-node: " << e.what() << "\n";
    return 1;
  }
}
