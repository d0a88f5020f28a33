// The lit-object scene's frame time at 800×600 (per vertex, per pixel, default light)
// and curvilinear subdivision level against the analytic torus and frame time; part of
// aquapool-bench ibl (ibl_bench.hpp).

#include <chrono>
#include <ctime>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "bench/harness/process_cpu.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/stats.hpp"
#include "bench/scenes/ibl_bench.hpp"
#include "bench/scenes/torus_deviation.hpp"
#include "render/gl_context.hpp"
#include "render/mesh/curvilinear.hpp"
#include "render/mesh/mesh_file.hpp"
#include "render/mesh/torus.hpp"
#include "render/renderer.hpp"
#include "render/scene_file.hpp"
#include "render/view.hpp"
#include "render/world.hpp"

namespace aquapool::bench::scenes {

using harness::Report;
using harness::Series;
using harness::Table;
using harness::fixed;
using harness::summarize;
using harness::text;

namespace {

using nlohmann::json;

constexpr std::uint32_t kWidth = 800, kHeight = 600;
constexpr int kWarmupFrames = 3;


// Median wall and process-CPU milliseconds (llvmpipe's rasterizer thread included) to
// step and render one 800×600 frame with its pixels read back, as a node does; a new
// tick every frame, so per-vertex colours are recomputed each time. On a shared machine
// the CPU time is what the frame costs, the wall time what it got.
struct FrameCost {
  double wall_ms = 0, cpu_ms = 0;
};

FrameCost median_frame_ms(render::OffscreenContext& context, const json& scene, std::uint32_t frames) {
  render::World world(render::parse_scene(scene));
  const pools::ProjectorElement projector = render::projector_for_view(world.scene().view, kWidth, kHeight);
  const pools::PipeElement pipe = render::single_channel_pipe(kWidth, kHeight);
  std::vector<double> wall, cpu;
  for (std::uint32_t f = 0; f < frames + kWarmupFrames; ++f) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = harness::process_cpu_ms();
    world.step({.tick = f, .data = {}});
    (void)render::render_frame(context, world, pipe, {&projector, 1});
    if (f >= kWarmupFrames) {
      wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      cpu.push_back(harness::process_cpu_ms() - cpu_start);
    }
  }
  return {summarize(wall).p50, summarize(cpu).p50};
}

json load_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  return json::parse(in);
}

}  // namespace

void run_lit_frame_times(const IblBenchOptions& options, Report& report) {
  auto context = render::create_offscreen_context(kWidth, kHeight);
  const json lit = load_json(options.scene);

  Table frames({"scene", "lighting", "triangles", "wall_ms_p50", "cpu_ms_p50", "fps_wall", "fps_cpu"});
  const std::string triangles =
      std::to_string(render::mesh::load_mesh(lit["objects"][0]["file"].get<std::string>()).triangle_count());
  // The panorama background is a per-pixel shader over the whole frame; rows without it
  // show what the lighting itself costs.
  const struct {
    const char* name;
    const char* mode;  // nullptr: no image_based_lighting, the mesh's default light
    const char* background;
  } variants[] = {{"default light", nullptr, "none"},
                  {"ibl per vertex", "per_vertex", "panorama"},
                  {"ibl per pixel", "per_pixel", "panorama"},
                  {"ibl per vertex, no background", "per_vertex", "none"},
                  {"ibl per pixel, no background", "per_pixel", "none"}};
  for (const auto& v : variants) {
    json scene = lit;
    json effects = json::array();
    for (const auto& e : scene["effects"]) {
      if (e["type"] != "image_based_lighting") {
        effects.push_back(e);
      } else if (v.mode) {
        json ibl = e;
        ibl["mode"] = v.mode;
        ibl["background"] = v.background;
        effects.push_back(ibl);
      }
    }
    scene["effects"] = effects;
    const FrameCost cost = median_frame_ms(*context, scene, options.frames);
    frames.add_row({options.scene.stem().string(), v.name, triangles, fixed(cost.wall_ms, 2), fixed(cost.cpu_ms, 2),
                    fixed(1000 / cost.wall_ms, 1), fixed(1000 / cost.cpu_ms, 1)});
  }
  report.table(text("lit-object frame time at ", kWidth, "x", kHeight, ", llvmpipe, one render thread, ",
                    options.frames, " frames, a new tick each"),
               frames, "ibl_frames.csv");

  // Subdivision of the paper's torus: contour error against cost.
  const render::mesh::TorusShape shape{0.7, 0.3, 16, 8};
  const render::mesh::TriangleMesh coarse = render::mesh::make_torus(shape);
  Table levels({"level", "triangles", "max_dev_%r", "rms_dev_%r", "subdivide_ms", "wall_ms_p50", "cpu_ms_p50"});
  Series max_series{"max deviation, % of minor radius", {}, {}}, rms_series{"RMS deviation, % of minor radius", {}, {}};
  Series frame_series{"frame CPU time, ms (800x600, per pixel)", {}, {}};
  for (std::uint32_t level = 0; level <= 4; ++level) {
    const auto start = std::chrono::steady_clock::now();
    const render::mesh::TriangleMesh refined = render::mesh::subdivide_curvilinear(coarse, level);
    const double subdivide_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const TorusDeviation d = torus_deviation(shape, refined);
    json scene = load_json(options.scene.parent_path() / "lit-torus.json");
    for (auto& e : scene["effects"]) {
      if (e["type"] == "curvilinear_smoothing") e["level"] = level;
    }
    const FrameCost cost = median_frame_ms(*context, scene, options.frames);
    levels.add_row({std::to_string(level), std::to_string(refined.triangle_count()), fixed(100 * d.max, 3),
                    fixed(100 * d.rms, 3), fixed(subdivide_ms, 2), fixed(cost.wall_ms, 2), fixed(cost.cpu_ms, 2)});
    max_series.x.push_back(level);
    max_series.y.push_back(100 * d.max);
    rms_series.x.push_back(level);
    rms_series.y.push_back(100 * d.rms);
    frame_series.x.push_back(level);
    frame_series.y.push_back(cost.cpu_ms);
  }
  report.table(text("curvilinear subdivision of a ", shape.major_segments, "x", shape.minor_segments,
                    " torus: distance from the analytic torus, and frame time (lit-torus scene)"),
               levels, "ibl_subdivision.csv");
  report.plot("ibl_subdivision.png",
              {.title = "Curvilinear subdivision: torus deviation and frame time against level",
               .x_label = "subdivision level (triangles x 4 per level)",
               .y_label = "% of minor radius  /  ms",
               .log_y = true},
              {max_series, rms_series, frame_series});

}

}  // namespace aquapool::bench::scenes
