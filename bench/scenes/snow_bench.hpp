#pragma once
// What the snow scene's accuracy costs in time (issue 4): for each normal method and
// cell size, the time to compute the street's normals, to step the simulation one tick
// and to draw an 800×600 frame, against the angular error of the normals on surfaces
// with known normals (a ridge roof, a sine bump); frame time against flake count; the
// default scene's frame rate and where its time goes; and what float depths do to a
// cell hit a million times. No server: the simulation and OSMesa frames only.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "bench/harness/command.hpp"
#include "render/snow/normals.hpp"
#include "render/snow/triangulation.hpp"

namespace aquapool::bench::scenes {

struct SnowBenchOptions {
  std::vector<double> cells{0.5, 0.25, 0.1, 0.05};
  std::vector<std::uint32_t> flakes{0, 1000, 2000, 8000, 32000};
  std::uint32_t frames = 30;         // timed frames per setting
  std::uint64_t warm_tick = 15000;   // the snow's age when timing starts (25 simulated minutes)
  std::uint32_t width = 800, height = 600;
  std::filesystem::path scene;       // scenes/snow.json
  std::filesystem::path out_dir = "out/snow";
};

int run_snow_bench(const SnowBenchOptions& options);

// One normal method at one cell size: the median time to compute the normals of every
// cover of the default street, and the angular error against the exact normals of a
// ridge roof and a sine bump sampled at that cell size, triangulated by `pattern`.
struct SnowNormalsResult {
  std::size_t points = 0;
  double normals_ms = 0;
  double ridge_mean_deg = 0, ridge_max_deg = 0, bump_mean_deg = 0, bump_max_deg = 0;
};
SnowNormalsResult measure_snow_normals(render::snow::NormalMethod method, double cell,
                                       render::snow::Pattern pattern = render::snow::Pattern::Paper);

// `aquapool-bench snow`: adds the subcommand and its options to `app`.
harness::Command add_snow_command(CLI::App& app);

}  // namespace aquapool::bench::scenes
