#include "bench/scenes/droplet_bench.hpp"

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <numeric>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/load_average.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/stats.hpp"
#include "client/data_files.hpp"
#include "render/droplet/droplet_simulation.hpp"
#include "render/effect_registry.hpp"
#include "render/effects/droplet_flow.hpp"
#include "render/gl_context.hpp"
#include "render/object_registry.hpp"
#include "render/objects/bump_surface.hpp"
#include "render/renderer.hpp"
#include "render/scene_file.hpp"
#include "render/view.hpp"
#include "render/world.hpp"

namespace aquapool::bench::scenes {

using harness::Report;
using harness::Series;
using harness::Summary;
using harness::Table;
using harness::fixed;
using harness::load_average;
using harness::percentile_sorted;
using harness::summarize;
using harness::text;

namespace {

using namespace render::droplet;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

// The scene's objects and effects as a render node builds them, kept open so the bench
// can reach the surface and the droplet simulation.
struct BuiltScene {
  render::Scene scene;
  std::vector<std::unique_ptr<render::SceneObject>> objects;
  std::vector<std::unique_ptr<render::Effect>> effects;
  render::BumpSurface* surface = nullptr;
  render::DropletFlow* flow = nullptr;

  explicit BuiltScene(render::Scene s) : scene(std::move(s)) {
    for (const auto& spec : scene.objects) objects.push_back(render::builtin_objects().create(spec, scene));
    for (const auto& spec : scene.effects) effects.push_back(render::builtin_effects().create(spec, scene));
    const render::WorldParts parts{.objects = objects, .effects = effects};
    for (const auto& e : effects) e->connect(parts);
    const auto flows = parts.effects_of_type<render::DropletFlow>();
    const auto surfaces = parts.objects_of_type<render::BumpSurface>();
    if (flows.empty() || surfaces.empty()) throw std::runtime_error(scene.name + ": needs a bump_surface and a droplet_flow");
    flow = flows[0];
    surface = surfaces[0];
  }
  double bump_height_m() const {
    for (const auto& spec : scene.objects) {
      if (spec.type == "bump_surface") return spec.params.value("bump_height", 0.004);
    }
    return 0;
  }
};

// Seeded starting points: `count` droplets in the band under the top edge (paths) or
// anywhere on the plane (timing).
std::vector<Droplet> starts(const PlaneFrame& plane, std::uint32_t count, bool top_band, std::uint64_t seed) {
  std::uint64_t state = seed;
  const auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  std::vector<Droplet> out;
  for (std::uint32_t i = 0; i < count; ++i) {
    const double s = 0.05 + 0.9 * uniform();
    const double t = top_band ? 0.97 - 0.03 * uniform() : 0.05 + 0.9 * uniform();
    out.push_back({.position = plane.point(s, t)});
  }
  return out;
}

constexpr std::uint32_t kCounts[3] = {100, 1000, 10000};

double median_step_us(const BumpMap& bumps, const PlaneFrame& plane, const DropletPhysics& physics, std::uint32_t count,
                      const DropletBenchOptions& o) {
  std::vector<double> samples;
  for (std::uint32_t r = 0; r < o.repeats; ++r) {
    std::vector<Droplet> droplets = starts(plane, count, false, 11 + r);
    const auto t0 = Clock::now();
    for (std::uint32_t t = 0; t < o.timing_ticks; ++t) {
      for (Droplet& d : droplets) step_tick(d, bumps, plane, physics);
    }
    samples.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / o.timing_ticks);
  }
  return summarize(samples).p50;
}

// Every droplet's position at every tick until it leaves the plane.
using Paths = std::vector<std::vector<Eigen::Vector3d>>;

Paths trace(const BumpMap& bumps, const PlaneFrame& plane, const DropletPhysics& physics, const DropletBenchOptions& o) {
  Paths paths;
  for (Droplet d : starts(plane, o.paths, true, 5)) {
    std::vector<Eigen::Vector3d> path{d.position};
    for (std::uint32_t t = 0; t < o.path_ticks; ++t) {
      step_tick(d, bumps, plane, physics);
      const Eigen::Vector2d st = plane.coordinates(d.position);
      if (st.x() < 0 || st.x() > 1 || st.y() < 0 || st.y() > 1) break;
      path.push_back(d.position);
    }
    paths.push_back(std::move(path));
  }
  return paths;
}

// Per droplet, the largest distance from the reference over the ticks both are on the
// plane; median and 90th percentile over droplets, in mm.
std::pair<double, double> deviation_mm(const Paths& paths, const Paths& reference) {
  std::vector<double> worst;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    double w = 0;
    for (std::size_t t = 0; t < std::min(paths[i].size(), reference[i].size()); ++t) {
      w = std::max(w, (paths[i][t] - reference[i][t]).norm());
    }
    worst.push_back(1000 * w);
  }
  std::sort(worst.begin(), worst.end());
  return {percentile_sorted(worst, 50), percentile_sorted(worst, 90)};
}

// How far the bumps push droplets sideways: the median over droplets of their largest
// distance across the fall line from where they started, in mm.
double meander_mm(const Paths& paths, const PlaneFrame& plane) {
  std::vector<double> sideways;
  for (const auto& path : paths) {
    double w = 0;
    for (const auto& p : path) w = std::max(w, std::abs((p - path.front()).dot(plane.right)));
    sideways.push_back(1000 * w);
  }
  return summarize(sideways).p50;
}

}  // namespace

DropletKnobSweep measure_droplet_knobs(const DropletBenchOptions& o) {
  const BuiltScene built(render::load_scene(o.scene));
  const render::Image& texture = built.surface->texture();
  const std::shared_ptr<const BumpMap>& full_bumps = built.surface->bumps();
  const PlaneFrame& plane = built.surface->plane();
  const DropletPhysics& physics_of_scene = built.flow->simulation().physics();
  DropletKnobSweep sweep;
  const std::uint32_t full = sweep.full_resolution = full_bumps->width();

  const auto knob = [](std::string name, std::string value, std::uint32_t sub_steps, std::uint32_t footprint,
                       std::uint32_t resolution) {
    DropletKnobResult r;
    r.knob = std::move(name);
    r.value = std::move(value);
    r.sub_steps = sub_steps;
    r.footprint = footprint;
    r.resolution = resolution;
    return r;
  };
  sweep.rows.push_back(knob("paper", "1 step/1 normal/scene map", 1, 1, full));
  for (std::uint32_t s : {2u, 4u, 8u, 16u}) sweep.rows.push_back(knob("sub_steps", std::to_string(s), s, 1, full));
  for (std::uint32_t k : {3u, 5u, 7u}) {
    sweep.rows.push_back(knob("footprint", std::to_string(k) + "x" + std::to_string(k), 1, k, full));
  }
  for (std::uint32_t r : {50u, 100u, 400u}) sweep.rows.push_back(knob("resolution", std::to_string(r), 1, 1, r));

  // The reference: the paper's model (one normal, full resolution) at 64 sub-steps.
  DropletPhysics fine = physics_of_scene;
  fine.sub_steps = 64;
  fine.footprint = 1;
  const Paths reference = trace(*full_bumps, plane, fine, o);
  sweep.reference_meander_mm = meander_mm(reference, plane);
  for (DropletKnobResult& k : sweep.rows) {
    std::cerr << "droplet: " << k.knob << " " << k.value << " ...\n";
    DropletPhysics physics = physics_of_scene;
    physics.sub_steps = k.sub_steps;
    physics.footprint = k.footprint;
    const BumpMap bumps = k.resolution == full
                              ? *full_bumps
                              : BumpMap::from_luminance(render::texture_luminance(texture), k.resolution, built.bump_height_m(), plane.size_m);
    for (int i = 0; i < 3; ++i) k.us_per_step[i] = median_step_us(bumps, plane, physics, kCounts[i], o);
    const Paths paths = trace(bumps, plane, physics, o);
    std::tie(k.deviation_p50_mm, k.deviation_p90_mm) = deviation_mm(paths, reference);
    k.meander_mm = meander_mm(paths, plane);
  }
  return sweep;
}

int run_droplet_bench(const DropletBenchOptions& o) {
  Report report(o.out_dir, std::cout);
  std::cout << "droplet bench: " << o.scene << ", load " << load_average() << "\n";
  const DropletKnobSweep sweep = measure_droplet_knobs(o);
  std::cout << "droplet bench: bump map " << sweep.full_resolution << " texels across\n";
  Table table({"knob", "value", "sub_steps", "footprint", "resolution", "us_step_100", "us_step_1000",
               "us_step_10000", "ns_per_droplet_step", "dev_p50_mm", "dev_p90_mm", "meander_mm"});
  for (const DropletKnobResult& c : sweep.rows) {
    table.add_row({c.knob, c.value, std::to_string(c.sub_steps), std::to_string(c.footprint), std::to_string(c.resolution),
                   fixed(c.us_per_step[0], 1), fixed(c.us_per_step[1], 1), fixed(c.us_per_step[2], 1),
                   fixed(1000 * c.us_per_step[1] / kCounts[1], 1), fixed(c.deviation_p50_mm, 3),
                   fixed(c.deviation_p90_mm, 3), fixed(c.meander_mm, 2)});
  }
  report.table(text("accuracy against time, ", o.paths, " paths of ", o.path_ticks,
                    " ticks against the paper's model at 64 sub-steps (reference meander ",
                    fixed(sweep.reference_meander_mm, 2), " mm); step time median of ", o.repeats, " runs of ",
                    o.timing_ticks, " ticks"),
               table, "droplet_accuracy.csv");

  std::vector<Series> series;
  for (const std::string knob : {"sub_steps", "footprint", "resolution"}) {
    Series s{.title = knob, .x = {}, .y = {}};
    for (const DropletKnobResult& row : sweep.rows) {
      if (row.knob != knob && row.knob != "paper") continue;
      s.x.push_back(row.us_per_step[1]);
      s.y.push_back(row.deviation_p50_mm);
    }
    // Left to right, so each knob's line reads as "more time buys ...".
    std::vector<std::size_t> order(s.x.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
    Series sorted{.title = s.title, .x = {}, .y = {}};
    for (std::size_t i : order) {
      sorted.x.push_back(s.x[i]);
      sorted.y.push_back(s.y[i]);
    }
    series.push_back(std::move(sorted));
  }
  report.plot("droplet_accuracy.png",
              {.title = "droplet: path deviation vs step time (1,000 droplets)",
               .x_label = "us per step, 1,000 droplets", .y_label = "median max path deviation, mm", .log_x = true,
               .log_y = true},
              series);

  // Frame rate of the scene itself: step + draw + read back, as a render node does.
  std::ifstream in(o.scene);
  const json scene_json = json::parse(in);
  auto context = render::create_offscreen_context(o.width, o.height);
  Table frames({"frame", "droplets_p50", "frames", "p50_ms", "p99_ms", "fps_at_p50"});
  const auto add_frame_row = [&](const std::string& what, const json& j) {
    std::cerr << "droplet: frames, " << what << " ...\n";
    render::World world(render::parse_scene(j));
    const auto pipe = render::single_channel_pipe(o.width, o.height);
    const auto projector = render::projector_for_view(world.scene().view, o.width, o.height);
    const std::uint64_t first = 1200;  // the steady state: the first droplets have spread
    world.step({.tick = first, .data = {}});
    (void)render::render_frame(*context, world, pipe, {&projector, 1});
    std::vector<double> ms;
    for (std::uint64_t t = first + 1; t <= first + o.frames; ++t) {
      const auto t0 = Clock::now();
      world.step({.tick = t, .data = {}});
      const render::Image image = render::render_frame(*context, world, pipe, {&projector, 1});
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    // The same simulation outside the World, to count its droplets (deterministic).
    std::vector<double> counts;
    if (j["effects"].empty()) {
      counts.push_back(0);
    } else {
      BuiltScene counted(render::parse_scene(j));
      for (std::uint64_t t = first + 1; t <= first + o.frames; ++t) {
        counted.flow->step({.tick = t, .data = {}});
        counts.push_back(static_cast<double>(counted.flow->simulation().droplets().size()));
      }
    }
    const Summary s = summarize(ms);
    frames.add_row({what, fixed(summarize(counts).p50, 0), std::to_string(ms.size()), fixed(s.p50, 2), fixed(s.p99, 2),
                    fixed(1000 / s.p50, 1)});
  };
  json surface_only = scene_json, no_trails = scene_json;
  surface_only["effects"] = json::array();
  no_trails["effects"] = json::array({scene_json["effects"][0]});
  add_frame_row("surface only", surface_only);
  add_frame_row("+ droplets", no_trails);
  add_frame_row("+ droplets + trails (scene)", scene_json);
  report.table(text("frames at ", o.width, "x", o.height, ", llvmpipe LP_NUM_THREADS=", std::getenv("LP_NUM_THREADS")),
               frames, "droplet_frames.csv");
  report.print_written();

  return 0;
}

harness::Command add_droplet_command(CLI::App& app) {
  const auto options = std::make_shared<DropletBenchOptions>();
  options->scene = client::data_file("scenes/droplet.json");
  auto* command = app.add_subcommand("droplet", "droplet scene: accuracy knobs against step time, frame rate");
  command->add_option("--scene", options->scene, "droplet scene")->check(CLI::ExistingFile)->capture_default_str();
  command->add_option("--paths", options->paths, "droplets per path comparison")->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  command->add_option("--path-ticks", options->path_ticks, "ticks per compared path")->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  command->add_option("--repeats", options->repeats, "timed runs per cell")->check(CLI::Range(1u, 1000u))
      ->capture_default_str();
  command->add_option("--frames", options->frames, "frames per frame-rate row")->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where tables, CSV and plots go");
  return {command, [options] { return run_droplet_bench(*options); }};
}

}  // namespace aquapool::bench::scenes
