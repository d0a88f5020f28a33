#include "bench/accuracy/scene_knobs.hpp"

#include <chrono>
#include <string>

#include "bench/harness/stats.hpp"
#include "bench/harness/table.hpp"
#include "bench/scenes/snow_bench.hpp"
#include "bench/scenes/torus_deviation.hpp"
#include "render/mesh/curvilinear.hpp"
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
  const render::mesh::TorusShape shape{0.7, 0.3, 16, 8};
  const render::mesh::TriangleMesh coarse = render::mesh::make_torus(shape);
  std::vector<AccuracyRow> rows;
  for (std::uint32_t level = 0; level <= max_level; ++level) {
    std::vector<double> ms;
    render::mesh::TriangleMesh refined;
    for (int repeat = 0; repeat < 5; ++repeat) {
      const auto start = std::chrono::steady_clock::now();
      refined = render::mesh::subdivide_curvilinear(coarse, level);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    const scenes::TorusDeviation d = scenes::torus_deviation(shape, refined);
    rows.push_back({"curvilinear", "subdivision level",
                    "level " + std::to_string(level) + " (" + std::to_string(refined.triangle_count()) + " triangles)",
                    harness::summarize(ms).p50, 100 * d.max, "% of the minor radius, largest distance",
                    "the analytic 16x8 torus at every triangle's corners, edge midpoints and centroid; time: the "
                    "subdivision, median of 5 (frame time: aquapool-bench ibl)",
                    level == kTorusLevel});
  }
  return rows;
}

}  // namespace aquapool::bench::accuracy
