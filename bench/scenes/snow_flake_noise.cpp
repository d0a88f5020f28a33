#include "bench/scenes/snow_flake_noise.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "bench/harness/stats.hpp"
#include "render/snow/flakes.hpp"
#include "render/snow/snow_field.hpp"

namespace aquapool::bench::scenes {

namespace snow = render::snow;

FlakeNoise measure_flake_noise(const FlakeNoiseSpec& spec) {
  snow::FlakeSettings flakes;  // the defaults are scenes/snow.json's sky, intensity and tick
  flakes.seed = spec.seed;
  flakes.flakes = spec.flakes;
  // 8 m square in the sky's middle, far from its edges (flutter sways a flake < 0.1 m).
  snow::CoverSpec ground{.name = "open", .min_x = -4, .min_z = 0, .size_x = 8, .size_z = 8, .walls = {}};
  snow::CoverSettings settings;
  settings.cell_size = spec.cell;
  std::vector<std::unique_ptr<snow::SnowCover>> covers;
  covers.push_back(std::make_unique<snow::SnowCover>(ground, settings));
  snow::SnowField field(std::move(covers), {});
  snow::FlakeSystem system(flakes);

  std::vector<double> step_ms;
  step_ms.reserve(spec.ticks);
  for (std::uint64_t t = 0; t < spec.ticks; ++t) {
    const auto start = std::chrono::steady_clock::now();
    system.step(field);
    step_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }

  FlakeNoise r;
  r.step_ms = harness::summarize(step_ms).p50;
  const double seconds = static_cast<double>(spec.ticks) * flakes.seconds_per_tick;
  r.expected_m = flakes.intensity_m_per_hour * seconds / 3600;
  const snow::SnowCover& cover = field.cover(0);
  // A flake lands on the point nearest it, so a point collects a Poisson count of the
  // flakes born over its cell: λ = births per second × seconds × cell ÷ sky.
  const double lifetime_s = (flakes.sky_height - flakes.floor_y) / flakes.fall_speed;
  const double cell_area = cover.step_x() * cover.step_z();
  const double lambda = spec.flakes / lifetime_s * seconds * cell_area / (flakes.sky_size_x * flakes.sky_size_z);
  r.poisson_rms = lambda > 0 ? 1 / std::sqrt(lambda) : 0;
  double sum = 0, sum_squares = 0;
  for (std::uint32_t row = 1; row + 1 < cover.rows(); ++row) {
    for (std::uint32_t column = 1; column + 1 < cover.columns(); ++column) {
      const double relative = cover.depth(cover.index(column, row)) / r.expected_m - 1;
      sum += relative;
      sum_squares += relative * relative;
      ++r.points;
    }
  }
  r.mean_relative = sum / static_cast<double>(r.points);
  r.rms_relative = std::sqrt(sum_squares / static_cast<double>(r.points));
  return r;
}

}  // namespace aquapool::bench::scenes
