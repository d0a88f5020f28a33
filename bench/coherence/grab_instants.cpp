#include "bench/coherence/grab_instants.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace aquapool::bench::coherence {

std::vector<std::int64_t> stratified_instants(std::int64_t start_ns, std::int64_t slot_ns, std::uint32_t count,
                                              std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<std::int64_t> within(0, slot_ns - 1);
  std::vector<std::int64_t> instants;
  instants.reserve(count);
  for (std::uint32_t k = 0; k < count; ++k) instants.push_back(start_ns + k * slot_ns + within(random));
  return instants;
}

double free_mode_expected(const std::vector<double>& phases_ns, double frame_ns, double update_ns) {
  if (phases_ns.empty() || frame_ns <= 0 || update_ns <= 0) return 0;
  constexpr int kSteps = 2000;
  double spread_sum = 0;
  for (int s = 0; s < kSteps; ++s) {
    const double u = frame_ns * (s + 0.5) / kSteps;  // where in the first node's frame the update lands
    double first = INFINITY, last = -INFINITY;
    for (const double phase : phases_ns) {
      const double p = std::fmod(std::fmod(phase, frame_ns) + frame_ns, frame_ns);
      const double next = p >= u ? p : p + frame_ns;  // the node's next frame after u
      first = std::min(first, next);
      last = std::max(last, next);
    }
    spread_sum += last - first;
  }
  return std::min(1.0, spread_sum / kSteps / update_ns);
}

}  // namespace aquapool::bench::coherence
