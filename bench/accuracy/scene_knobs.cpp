#include "bench/accuracy/scene_knobs.hpp"

#include <chrono>
#include <functional>
#include <string>

#include "bench/harness/stats.hpp"
#include "bench/harness/table.hpp"
#include "bench/scenes/snow_bench.hpp"
#include "bench/scenes/snow_flake_noise.hpp"
#include "bench/scenes/torus_deviation.hpp"
#include "render/mesh/curvilinear.hpp"
#include "render/mesh/pn_triangles.hpp"
#include "render/mesh/torus.hpp"
#include "render/snow/normals.hpp"
#include "render/snow/triangulation.hpp"

namespace aquapool::bench::accuracy {

namespace {

namespace snow = render::snow;

// What scenes/snow.json states.
constexpr snow::NormalMethod kSnowNormals = snow::NormalMethod::Paired;
constexpr double kSnowCell = 0.25;
constexpr snow::Pattern kSnowPattern = snow::Pattern::Paper;
constexpr std::uint32_t kSnowFlakes = 4000;
// What scenes/lit-torus.json states.
constexpr std::uint32_t kTorusLevel = 3;

constexpr const char* kSnowReference =
    "exact normals of a ridge roof and a sine bump sampled at the cell size (error: mean of the two surfaces' mean "
    "angular errors); time: the default street's normals, median of 15";

std::string cell_text(double cell) { return harness::fixed(cell, 2) + " m"; }

}  // namespace

std::vector<AccuracyRow> snow_rows(const std::vector<double>& cells) {
  std::vector<AccuracyRow> rows;
  for (snow::NormalMethod method : {snow::NormalMethod::Single, snow::NormalMethod::Paired, snow::NormalMethod::Faces}) {
    for (double cell : cells) {
      const auto r = scenes::measure_snow_normals(method, cell, kSnowPattern);
      // One knob per method, so each method's cell sizes make one line of the plot.
      rows.push_back({"snow", std::string(snow::normal_method_name(method)) + " normals x cell size",
                      std::string(snow::normal_method_name(method)) + " " + cell_text(cell),
                      r.normals_ms, (r.ridge_mean_deg + r.bump_mean_deg) / 2, "deg mean angular error", kSnowReference,
                      method == kSnowNormals && cell == kSnowCell});
    }
  }
  // Only face normals see the triangulation (single and paired use the grid's
  // neighbours), so the patterns are compared with them.
  for (snow::Pattern pattern : {snow::Pattern::Uniform, snow::Pattern::Alternating, snow::Pattern::Paper}) {
    const auto r = scenes::measure_snow_normals(snow::NormalMethod::Faces, kSnowCell, pattern);
    rows.push_back({"snow", "triangulation pattern",
                    std::string(snow::pattern_name(pattern)) + " (faces " + cell_text(kSnowCell) + ")",
                    r.normals_ms, (r.ridge_mean_deg + r.bump_mean_deg) / 2, "deg mean angular error", kSnowReference,
                    false});
  }
  return rows;
}

std::vector<AccuracyRow> triangulation_rows() {
  // An 8 m square cover at the scene's cell size, as the flake rows' cover.
  const auto points = static_cast<std::uint32_t>(8 / kSnowCell) + 1;
  const std::string reference = "the straight creases of the snow paper's figures 2-4 on an 8 m cover at " +
                                cell_text(kSnowCell) + " (" + std::to_string(points - 1) + "x" +
                                std::to_string(points - 1) +
                                " quads; error: mean over quads of the quads in the straight run of diagonals "
                                "through it; alternating's zigzag is not a straight run); time: its triangulation, "
                                "median of 15";
  std::vector<AccuracyRow> rows;
  for (snow::Pattern pattern : {snow::Pattern::Uniform, snow::Pattern::Alternating, snow::Pattern::Paper}) {
    std::vector<double> ms;
    std::size_t triangles = 0;
    for (int repeat = 0; repeat < 15; ++repeat) {
      const auto start = std::chrono::steady_clock::now();
      triangles = snow::triangulate(points, points, pattern).size() / 3;
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    rows.push_back({"snow-triangulation", "triangulation pattern",
                    std::string(snow::pattern_name(pattern)) + " (" + std::to_string(triangles) + " triangles)",
                    harness::summarize(ms).p50, snow::mean_straight_diagonal_run(points, points, pattern),
                    "quads per straight diagonal run", reference, pattern == kSnowPattern});
  }
  return rows;
}

std::vector<AccuracyRow> flake_rows(const std::vector<std::uint32_t>& counts, std::uint64_t ticks) {
  const std::string reference =
      "the closed form intensity x time (0.3 m/h) on an open 8 m cover of the default street's sky, " +
      harness::fixed(static_cast<double>(ticks) / 600, 0) +
      " simulated minutes (error: RMS over its interior points of depth / expected - 1); time: one simulation tick, "
      "median over the ticks";
  std::vector<AccuracyRow> rows;
  for (std::uint32_t flakes : counts) {
    const auto r = scenes::measure_flake_noise({.flakes = flakes, .ticks = ticks, .cell = kSnowCell});
    rows.push_back({"snow-flakes", "flake count", std::to_string(flakes) + " flakes", r.step_ms, 100 * r.rms_relative,
                    "% RMS depth scatter", reference, flakes == kSnowFlakes});
  }
  return rows;
}

std::vector<AccuracyRow> droplet_rows(const scenes::DropletBenchOptions& options, const std::string& scene,
                                      bool with_default) {
  const scenes::DropletKnobSweep sweep = scenes::measure_droplet_knobs(options);
  const std::string reference = "the paper's model at 64 sub-steps, " + std::to_string(options.paths) + " paths of " +
                                std::to_string(options.path_ticks) +
                                " ticks (error: median over droplets of the largest distance); time: one step of "
                                "1,000 droplets, median of " + std::to_string(options.repeats);
  std::vector<AccuracyRow> rows;
  for (const auto& r : sweep.rows) {
    rows.push_back({scene, r.knob == "paper" ? "paper's model" : r.knob, r.value, r.us_per_step[1] / 1000,
                    r.deviation_p50_mm, "mm path deviation", reference, with_default && r.knob == "paper"});
  }
  return rows;
}

std::vector<AccuracyRow> curvilinear_rows(std::uint32_t max_level) {
  namespace mesh = render::mesh;
  const mesh::TorusShape shape{0.7, 0.3, 16, 8};
  const mesh::TriangleMesh coarse = mesh::make_torus(shape);
  std::vector<AccuracyRow> rows;
  // One refinement's row: its time (median of 5) and its largest distance from the torus.
  const auto row = [&](const std::string& knob, const std::string& name,
                       const std::function<mesh::TriangleMesh()>& refine, bool is_default) {
    std::vector<double> ms;
    mesh::TriangleMesh refined;
    for (int repeat = 0; repeat < 5; ++repeat) {
      const auto start = std::chrono::steady_clock::now();
      refined = refine();
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    const scenes::TorusDeviation d = scenes::torus_deviation(shape, refined);
    rows.push_back({"curvilinear", knob, name + " (" + std::to_string(refined.triangle_count()) + " triangles)",
                    harness::summarize(ms).p50, 100 * d.max, "% of the minor radius, largest distance",
                    "the analytic 16x8 torus at every triangle's corners, edge midpoints and centroid: the facets' "
                    "distance, which the contour shows; time: the refinement, median of 5 (frame time: "
                    "aquapool-bench ibl)",
                    is_default});
  };
  for (std::uint32_t level = 0; level <= max_level; ++level) {
    row("curvilinear f3 x level", "level " + std::to_string(level),
        [&] { return mesh::subdivide_curvilinear(coarse, level); }, level == kTorusLevel);
  }
  // The paper's one-sided curves at the scene's level; f3 at that level is the row above.
  for (mesh::EdgeCurve curve : {mesh::EdgeCurve::F1, mesh::EdgeCurve::F2}) {
    row("edge curve (level " + std::to_string(kTorusLevel) + ")",
        std::string(mesh::edge_curve_name(curve)) + " level " + std::to_string(kTorusLevel),
        [&] { return mesh::subdivide_curvilinear(coarse, kTorusLevel, curve); }, false);
  }
  for (std::uint32_t level = 1; level <= max_level; ++level) {
    row("PN triangles x level", "PN level " + std::to_string(level), [&] { return mesh::subdivide_pn(coarse, level); },
        false);
  }
  return rows;
}

}  // namespace aquapool::bench::accuracy
