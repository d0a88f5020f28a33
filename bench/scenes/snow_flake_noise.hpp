#pragma once
// What the flake count buys: the snow's graininess. Snowfall brings down a fixed depth
// per hour however many flakes carry it, so fewer flakes means bigger ones, and the
// depth a point collects scatters more around the closed form, intensity × time. This
// drops the snowfall of scenes/snow.json (its sky, intensity and tick) on one flat open
// cover away from its edges and measures that scatter and the time a tick takes.

#include <cstddef>
#include <cstdint>

namespace aquapool::bench::scenes {

struct FlakeNoiseSpec {
  std::uint32_t flakes = 4000;  // in the air, as scenes/snow.json's "flakes"
  std::uint64_t ticks = 3000;   // 0.1 simulated seconds each
  double cell = 0.25;           // m, the cover's point spacing
  std::uint64_t seed = 1;
};

struct FlakeNoise {
  std::size_t points = 0;         // interior points scored (edge points are capped lower)
  double expected_m = 0;          // intensity × simulated time: the closed form
  double mean_relative = 0;       // mean depth ÷ expected − 1
  double rms_relative = 0;        // RMS over points of depth ÷ expected − 1
  double poisson_rms = 0;         // 1/√λ, λ the flakes a point expects: the RMS of counting
  double step_ms = 0;             // median over the ticks of one step
};

// Throws std::invalid_argument (the snowfall's or the cover's) for an impossible spec.
FlakeNoise measure_flake_noise(const FlakeNoiseSpec& spec);

}  // namespace aquapool::bench::scenes
