#include "bench/scenes/present_cost_bench.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/process_cpu.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/stats.hpp"
#include "client/data_files.hpp"
#include "render/gl_context.hpp"
#include "render/renderer.hpp"
#include "render/scene_file.hpp"
#include "render/view.hpp"
#include "render/window_context.hpp"
#include "render/world.hpp"

namespace aquapool::bench::scenes {

namespace {

constexpr std::uint32_t kWidth = 800, kHeight = 600;
constexpr int kWarmupFrames = 3;


double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

struct Samples {
  std::vector<double> wall, cpu, swap;
};

// `frames` frames of `world` into `context`, continuing its tick from `tick`; a window
// is swapped after each, as a node presents.
void time_frames(render::OffscreenContext& context, render::WindowContext* window, render::World& world,
                 std::uint64_t& tick, std::uint32_t frames, Samples& out) {
  const pools::ProjectorElement projector = render::projector_for_view(world.scene().view, kWidth, kHeight);
  const pools::PipeElement pipe = render::single_channel_pipe(kWidth, kHeight);
  for (std::uint32_t f = 0; f < frames + kWarmupFrames; ++f) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = harness::process_cpu_ms();
    world.step({.tick = tick++, .data = {}});
    (void)render::render_frame(context, world, pipe, {&projector, 1});
    double swap_ms = 0;
    if (window) {
      const auto swap_start = std::chrono::steady_clock::now();
      (void)window->swap();
      swap_ms = ms_since(swap_start);
    }
    if (f < kWarmupFrames) continue;
    out.wall.push_back(ms_since(start));
    out.cpu.push_back(harness::process_cpu_ms() - cpu_start);
    if (window) out.swap.push_back(swap_ms);
  }
}

nlohmann::json load_scene(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  return nlohmann::json::parse(in);
}

}  // namespace

int run_present_cost_bench(const PresentCostOptions& options) {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    throw std::runtime_error("present-cost needs an X server for its window ($DISPLAY is unset); run it as "
                             "xvfb-run -a -s \"-screen 0 1024x768x24\" aquapool-bench present-cost");
  }
  std::vector<std::filesystem::path> scenes = options.scenes;
  if (scenes.empty()) {
    for (const char* name : {"fan.json", "snow.json", "droplet.json", "lit-object.json"}) {
      scenes.push_back(client::data_file(std::string("scenes/") + name));
    }
  }
  auto offscreen = render::create_offscreen_context(kWidth, kHeight);
  // No swap interval: the cost of presenting, not the wait for a vertical blank.
  render::WindowOptions window_options;
  window_options.title = "aquapool present-cost";
  window_options.vsync = false;
  auto window = render::WindowContext::open(kWidth, kHeight, window_options);
  const std::uint32_t per_round = std::max(1u, options.frames / options.rounds);

  harness::Report report(options.out_dir, std::cout);
  harness::Table table({"scene", "offscreen_wall_ms_p50", "window_wall_ms_p50", "window_over_offscreen",
                        "offscreen_cpu_ms_p50", "window_cpu_ms_p50", "swap_ms_p50", "swap_ms_p99", "frames"});
  for (const auto& path : scenes) {
    const auto scene = render::parse_scene(load_scene(path));
    // One world per presentation, so each steps through the same ticks.
    render::World off_world(scene), window_world(scene);
    std::uint64_t off_tick = 0, window_tick = 0;
    Samples off, shown;
    for (std::uint32_t round = 0; round < options.rounds; ++round) {
      time_frames(*offscreen, nullptr, off_world, off_tick, per_round, off);
      time_frames(*window, window.get(), window_world, window_tick, per_round, shown);
    }
    const auto off_wall = harness::summarize(off.wall), window_wall = harness::summarize(shown.wall);
    const auto swap = harness::summarize(shown.swap);
    table.add_row({path.stem().string(), harness::fixed(off_wall.p50, 2), harness::fixed(window_wall.p50, 2),
                   harness::fixed(window_wall.p50 / off_wall.p50, 2), harness::fixed(harness::summarize(off.cpu).p50, 2),
                   harness::fixed(harness::summarize(shown.cpu).p50, 2), harness::fixed(swap.p50, 3),
                   harness::fixed(swap.p99, 3), std::to_string(off_wall.count)});
  }
  report.table(harness::text("the cost of presenting: frame time at ", kWidth, "x", kHeight,
                             " off screen (OSMesa) and in a window (GLX, swap interval 0, swap + XSync) on DISPLAY=",
                             display, ", llvmpipe, one render thread; ", options.rounds,
                             " alternating rounds; the X server's own CPU is not in cpu_ms"),
               table, "present_cost.csv");
  report.print_written();
  return 0;
}

harness::Command add_present_cost_command(CLI::App& app) {
  const auto options = std::make_shared<PresentCostOptions>();
  auto* command = app.add_subcommand("present-cost", "frame time per scene in a window against off screen (needs X)");
  command->add_option("--scenes", options->scenes, "scene files (default: fan, snow, droplet, lit object)")
      ->check(CLI::ExistingFile);
  command->add_option("--frames", options->frames, "measured frames per scene and presentation")
      ->check(CLI::Range(1u, 100000u))->capture_default_str();
  command->add_option("--rounds", options->rounds, "alternating off-screen/window rounds")
      ->check(CLI::Range(1u, 100u))->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where the table and CSV go");
  return {command, [options] { return run_present_cost_bench(*options); }};
}

}  // namespace aquapool::bench::scenes
