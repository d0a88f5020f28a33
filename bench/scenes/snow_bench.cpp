#include "bench/scenes/snow_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/process_cpu.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/stats.hpp"
#include "client/data_files.hpp"
#include "render/gl_context.hpp"
#include "render/objects/street.hpp"
#include "render/renderer.hpp"
#include "render/scene_file.hpp"
#include "render/snow/cover.hpp"
#include "render/snow/normals.hpp"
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
using Clock = std::chrono::steady_clock;
namespace snow = render::snow;

constexpr snow::NormalMethod kMethods[] = {snow::NormalMethod::Single, snow::NormalMethod::Paired,
                                           snow::NormalMethod::Faces};

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}


// A known surface over a 6 m square: its height and its exact unit normal.
struct KnownSurface {
  const char* name;
  double (*height)(double x, double z);
  Eigen::Vector3d (*normal)(double x, double z);
};

constexpr double kSide = 6, kRise = 2, kBump = 0.5;

// A ridge along x at z = 3, sloping 2/3 down to both eaves. At the ridge the exact
// normal is the bisector of the two roof sides: straight up.
const KnownSurface kRidge{
    "ridge", [](double, double z) { return kRise * (1 - std::abs(z - kSide / 2) / (kSide / 2)); },
    [](double, double z) -> Eigen::Vector3d {
      const double d = z - kSide / 2;
      if (std::abs(d) < 1e-9) return Eigen::Vector3d::UnitY();
      return Eigen::Vector3d(0, 1, (d > 0 ? 1 : -1) * kRise / (kSide / 2)).normalized();
    }};

const KnownSurface kSineBump{
    "sine_bump",
    [](double x, double z) { return kBump * std::sin(std::numbers::pi * x / kSide) * std::sin(std::numbers::pi * z / kSide); },
    [](double x, double z) -> Eigen::Vector3d {
      const double k = std::numbers::pi / kSide;
      const double hx = kBump * k * std::cos(k * x) * std::sin(k * z);
      const double hz = kBump * k * std::sin(k * x) * std::cos(k * z);
      return Eigen::Vector3d(-hx, 1, -hz).normalized();
    }};

snow::HeightGrid sample(const KnownSurface& s, double cell) {
  auto n = static_cast<std::uint32_t>(std::lround(kSide / cell));
  n += n % 2;  // the ridge on a row of points, as SnowCover does for roofs
  const double step = kSide / n;
  snow::HeightGrid g{.columns = n + 1, .rows = n + 1, .step_x = step, .step_z = step, .origin_x = 0, .origin_z = 0,
                     .heights = {}};
  for (std::uint32_t r = 0; r <= n; ++r) {
    for (std::uint32_t c = 0; c <= n; ++c) g.heights.push_back(s.height(c * step, r * step));
  }
  return g;
}

struct AngularError {
  double mean_deg = 0, max_deg = 0;
};

AngularError normal_error(const KnownSurface& s, double cell, snow::NormalMethod method, snow::Pattern pattern) {
  const snow::HeightGrid g = sample(s, cell);
  const auto normals = snow::vertex_normals(g, method, pattern);
  AngularError e;
  for (std::uint32_t r = 0; r < g.rows; ++r) {
    for (std::uint32_t c = 0; c < g.columns; ++c) {
      const Eigen::Vector3d exact = s.normal(c * g.step_x, r * g.step_z);
      const double cosine = std::clamp(exact.dot(normals[g.index(c, r)].cast<double>()), -1.0, 1.0);
      const double deg = std::acos(cosine) * 180 / std::numbers::pi;
      e.mean_deg += deg;
      e.max_deg = std::max(e.max_deg, deg);
    }
  }
  e.mean_deg /= static_cast<double>(g.size());
  return e;
}

json load_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return json::parse(in);
}

json& effect_of(json& scene, const std::string& type) {
  for (json& e : scene.at("effects")) {
    if (e.at("type") == type) return e;
  }
  throw std::runtime_error("scene has no " + type + " effect");
}

// Renders a scene frame by frame as a node does, each frame one tick later.
class FrameTimer {
 public:
  FrameTimer(const SnowBenchOptions& o, render::OffscreenContext& context)
      : options_(o), context_(context), pipe_(render::single_channel_pipe(o.width, o.height)) {}

  struct Timing {
    double step_ms = 0, frame_ms = 0, frame_cpu_ms = 0;
  };

  Timing run(const json& scene_json) {
    render::World world(render::parse_scene(scene_json));
    const pools::ProjectorElement projector =
        render::projector_for_view(world.scene().view, options_.width, options_.height);
    world.step({.tick = options_.warm_tick, .data = {}});
    render::render_frame(context_, world, pipe_, {&projector, 1});
    std::vector<double> steps, frames, cpu;
    for (std::uint32_t f = 1; f <= options_.frames; ++f) {
      auto start = Clock::now();
      world.step({.tick = options_.warm_tick + f, .data = {}});
      steps.push_back(ms_since(start));
      start = Clock::now();
      const double cpu_start = harness::process_cpu_ms();
      render::render_frame(context_, world, pipe_, {&projector, 1});
      frames.push_back(ms_since(start));
      cpu.push_back(harness::process_cpu_ms() - cpu_start);
    }
    return {summarize(steps).p50, summarize(frames).p50, summarize(cpu).p50};
  }

 private:
  const SnowBenchOptions& options_;
  render::OffscreenContext& context_;
  pools::PipeElement pipe_;
};

// Median time to compute the normals of every cover of the street at `cell`.
double street_normals_ms(double cell, snow::NormalMethod method, snow::Pattern pattern, std::size_t& points) {
  const json street_scene = {{"name", "n"}, {"objects", json::array({{{"type", "street"}}})}, {"effects", json::array()}};
  const render::Scene scene = render::parse_scene(street_scene);
  const auto street = render::builtin_objects().create(scene.objects.front(), scene);
  std::vector<snow::HeightGrid> grids;
  points = 0;
  snow::CoverSettings settings;
  settings.cell_size = cell;
  for (const auto& spec : dynamic_cast<const render::Street&>(*street).covers()) {
    grids.push_back(snow::SnowCover(spec, settings).surface());
    points += grids.back().size();
  }
  std::vector<double> samples;
  for (int rep = 0; rep < 15; ++rep) {
    const auto start = Clock::now();
    for (const auto& g : grids) {
      const auto normals = snow::vertex_normals(g, method, pattern);
      if (normals.size() != g.size()) throw std::logic_error("vertex_normals returned the wrong count");
    }
    samples.push_back(ms_since(start));
  }
  return summarize(samples).p50;
}

void accuracy_against_time(const SnowBenchOptions& o, const json& base, FrameTimer& timer, Report& report) {
  Table table({"normals", "cell_m", "points", "normals_ms", "step_ms", "frame_ms", "frame_cpu_ms", "ridge_mean_deg", "ridge_max_deg",
               "bump_mean_deg", "bump_max_deg"});
  std::vector<Series> error_vs_time, error_vs_frame;
  for (snow::NormalMethod method : kMethods) {
    Series by_normals{std::string(snow::normal_method_name(method)), {}, {}};
    Series by_frame = by_normals;
    for (double cell : o.cells) {
      const SnowNormalsResult n = measure_snow_normals(method, cell);
      json scene = base;
      effect_of(scene, "snow_accumulation")["cell_size"] = cell;
      effect_of(scene, "snow_accumulation")["normals"] = std::string(snow::normal_method_name(method));
      const FrameTimer::Timing t = timer.run(scene);
      table.add_row({std::string(snow::normal_method_name(method)), fixed(cell, 2), std::to_string(n.points),
                     fixed(n.normals_ms, 3), fixed(t.step_ms, 3), fixed(t.frame_ms, 2), fixed(t.frame_cpu_ms, 2),
                     fixed(n.ridge_mean_deg, 3), fixed(n.ridge_max_deg, 2), fixed(n.bump_mean_deg, 3),
                     fixed(n.bump_max_deg, 2)});
      const double mean = (n.ridge_mean_deg + n.bump_mean_deg) / 2;
      by_normals.x.push_back(n.normals_ms);
      by_normals.y.push_back(mean);
      by_frame.x.push_back(t.frame_cpu_ms);
      by_frame.y.push_back(mean);
    }
    error_vs_time.push_back(std::move(by_normals));
    error_vs_frame.push_back(std::move(by_frame));
  }
  report.table(text("snow: normal error against time, per method and cell size (", o.width, "x", o.height,
                    ", snow aged ", o.warm_tick, " ticks)"),
               table, "snow-accuracy.csv");
  report.plot("snow-accuracy.png",
              {.title = "snow normals: error against time (one point per cell size)",
               .x_label = "street normals, ms per update",
               .y_label = "mean angular error, deg (ridge and sine bump)", .log_x = true, .log_y = true},
              error_vs_time);
  report.plot("snow-accuracy-frame.png",
              {.title = "snow: error against 800x600 frame time (one point per cell size)",
               .x_label = "frame, CPU ms (median)", .y_label = "mean angular error, deg (ridge and sine bump)",
               .log_x = true, .log_y = true},
              error_vs_frame);
}

void flakes_against_frame_time(const SnowBenchOptions& o, const json& base, FrameTimer& timer, Report& report) {
  Table table({"flakes", "step_ms", "frame_ms", "fps", "frame_cpu_ms"});
  Series frame{"frame, wall clock (draw incl. cover rebuild)", {}, {}}, frame_cpu{"frame, CPU", {}, {}},
      step{"simulation step", {}, {}};
  for (std::uint32_t flakes : o.flakes) {
    json scene = base;
    effect_of(scene, "snowfall")["flakes"] = flakes;
    const FrameTimer::Timing t = timer.run(scene);
    table.add_row({std::to_string(flakes), fixed(t.step_ms, 3), fixed(t.frame_ms, 2), fixed(1000 / t.frame_ms, 1),
                   fixed(t.frame_cpu_ms, 2)});
    frame.x.push_back(flakes);
    frame.y.push_back(t.frame_ms);
    frame_cpu.x.push_back(flakes);
    frame_cpu.y.push_back(t.frame_cpu_ms);
    step.x.push_back(flakes);
    step.y.push_back(t.step_ms);
  }
  report.table("snow: flake count against frame time", table, "snow-flakes.csv");
  report.plot("snow-flakes.png",
              {.title = "snow: flakes against time per frame", .x_label = "flakes in the air",
               .y_label = "ms (median)", .log_x = false, .log_y = false},
              {frame, frame_cpu, step});
}

// The default scene, and what each of its parts adds to a frame.
void frame_rate(const json& base, FrameTimer& timer, Report& report) {
  Table table({"drawn", "step_ms", "frame_ms", "fps", "frame_cpu_ms", "fps_by_cpu"});
  json street_only = base;
  street_only["effects"] = json::array();
  json cover_only = base;
  cover_only["effects"] = json::array({effect_of(cover_only, "snow_accumulation")});
  cover_only["effects"][0]["preset_depth"] = 0.12;
  const std::pair<const char*, const json*> parts[] = {
      {"street", &street_only}, {"street + still cover (preset 0.12 m)", &cover_only}, {"default scene", &base}};
  for (const auto& [name, scene] : parts) {
    const FrameTimer::Timing t = timer.run(*scene);
    table.add_row({name, fixed(t.step_ms, 3), fixed(t.frame_ms, 2), fixed(1000 / t.frame_ms, 1),
                   fixed(t.frame_cpu_ms, 2), fixed(1000 / t.frame_cpu_ms, 1)});
  }
  report.table("snow: frame rate of the default scene and where its time goes", table, "snow-frame.csv");
}

// A cell hit a million times in float, against the exact sum, with no maximum in the way.
void float_cell(Report& report) {
  Table table({"flake_depth_m", "hits", "exact_m", "float_m", "relative_error"});
  for (float flake : {1e-7f, 5e-6f, 1e-4f, 3.5e-3f}) {
    snow::CoverSpec cell;
    cell.size_x = cell.size_z = 2;
    snow::CoverSettings settings;
    settings.cell_size = 1;
    settings.max_depth = 1e30f;
    snow::SnowCover cover(cell, settings);
    constexpr int kHits = 1'000'000;
    for (int i = 0; i < kHits; ++i) cover.deposit(cover.index(1, 1), flake);
    const double exact = static_cast<double>(flake) * kHits;
    const double got = cover.depth(cover.index(1, 1));
    table.add_row({fixed(flake, 7), std::to_string(kHits), fixed(exact, 4), fixed(got, 4), fixed(got / exact - 1, 5)});
  }
  report.table("snow: one cell hit a million times (float depth, no maximum)", table, "snow-float.csv");
}

}  // namespace

SnowNormalsResult measure_snow_normals(snow::NormalMethod method, double cell, snow::Pattern pattern) {
  SnowNormalsResult r;
  r.normals_ms = street_normals_ms(cell, method, pattern, r.points);
  const AngularError ridge = normal_error(kRidge, cell, method, pattern);
  const AngularError bump = normal_error(kSineBump, cell, method, pattern);
  r.ridge_mean_deg = ridge.mean_deg;
  r.ridge_max_deg = ridge.max_deg;
  r.bump_mean_deg = bump.mean_deg;
  r.bump_max_deg = bump.max_deg;
  return r;
}

int run_snow_bench(const SnowBenchOptions& o) {
  Report report(o.out_dir, std::cout);
  const json base = load_json(o.scene);
  auto context = render::create_offscreen_context(o.width, o.height);
  FrameTimer timer(o, *context);
  frame_rate(base, timer, report);
  flakes_against_frame_time(o, base, timer, report);
  accuracy_against_time(o, base, timer, report);
  float_cell(report);
  report.print_written();

  return 0;
}

harness::Command add_snow_command(CLI::App& app) {
  const auto options = std::make_shared<SnowBenchOptions>();
  options->scene = client::data_file("scenes/snow.json");
  auto* command = app.add_subcommand("snow", "snow scene: normal error against time, flakes against frame time, frame rate");
  command->add_option("--cells", options->cells, "cell sizes, m")->capture_default_str();
  command->add_option("--flakes", options->flakes, "flake counts")->capture_default_str();
  command->add_option("--frames", options->frames, "timed frames per setting")->check(CLI::Range(1u, 10000u))
      ->capture_default_str();
  command->add_option("--warm-tick", options->warm_tick, "tick the snow has reached when timing starts")
      ->capture_default_str();
  command->add_option("--width", options->width, "frame width")->check(CLI::Range(16u, 4096u))->capture_default_str();
  command->add_option("--height", options->height, "frame height")->check(CLI::Range(16u, 4096u))->capture_default_str();
  command->add_option("--scene", options->scene, "snow scene")->check(CLI::ExistingFile)->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where tables, CSV and plots go");
  return {command, [options] { return run_snow_bench(*options); }};
}

}  // namespace aquapool::bench::scenes
