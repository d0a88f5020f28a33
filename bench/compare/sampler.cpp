#include "bench/compare/sampler.hpp"

#include <algorithm>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>

namespace aquapool::bench::compare {

SyncCount sample_displays(const std::vector<std::vector<ShownFrame>>& displays, const std::vector<std::int64_t>& instants) {
  if (displays.size() < 2) {
    throw std::invalid_argument("sampling coherence needs at least two displays, got " + std::to_string(displays.size()));
  }
  for (std::size_t d = 0; d < displays.size(); ++d) {
    const auto& frames = displays[d];
    const auto unordered = std::adjacent_find(frames.begin(), frames.end(), [](const ShownFrame& a, const ShownFrame& b) {
      return b.present_ns < a.present_ns;
    });
    if (unordered != frames.end()) {
      throw std::invalid_argument("display " + std::to_string(d) + "'s frames are not in present order at frame " +
                                  std::to_string(unordered - frames.begin()));
    }
  }
  SyncCount count;
  std::vector<std::uint64_t> shown(displays.size());
  for (const auto instant : instants) {
    bool complete = true;
    for (std::size_t d = 0; d < displays.size(); ++d) {
      const auto& frames = displays[d];
      const auto after = std::upper_bound(frames.begin(), frames.end(), instant,
                                          [](std::int64_t t, const ShownFrame& f) { return t < f.present_ns; });
      if (after == frames.begin() || std::prev(after)->sequence == 0) {
        complete = false;
        break;
      }
      shown[d] = std::prev(after)->sequence;
    }
    if (!complete) {
      count.missing += 1;
      continue;
    }
    count.samples += 1;
    const auto [low, high] = std::minmax_element(shown.begin(), shown.end());
    const auto steps = *high - *low;
    if (steps == 0) continue;
    count.out_of_sync += 1;
    if (steps == 1) count.one_step += 1;
    else count.more_steps += 1;
  }
  return count;
}

std::vector<std::int64_t> jittered_instants(std::int64_t first_ns, std::int64_t period_ns, std::size_t count,
                                            std::uint32_t seed) {
  if (period_ns <= 0) throw std::invalid_argument("sampling period must be positive, got " + std::to_string(period_ns) + " ns");
  std::mt19937 random(seed);
  std::uniform_int_distribution<std::int64_t> within(0, period_ns - 1);
  std::vector<std::int64_t> instants;
  for (std::size_t k = 0; k < count; ++k) instants.push_back(first_ns + static_cast<std::int64_t>(k) * period_ns + within(random));
  return instants;
}

std::vector<double> shown_latencies_ms(const std::vector<std::vector<ShownFrame>>& displays) {
  std::vector<double> latencies;
  for (const auto& frames : displays) {
    std::uint64_t previous = 0;
    for (const auto& frame : frames) {
      if (frame.sequence == 0 || frame.sequence == previous) continue;
      previous = frame.sequence;
      latencies.push_back(static_cast<double>(frame.present_ns - frame.sent_ns) / 1e6);
    }
  }
  return latencies;
}

}  // namespace aquapool::bench::compare
