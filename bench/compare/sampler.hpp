#pragma once
// The state-level coherence count of `aquapool-bench compare` (no rendering): given
// what each display showed at each of its frames, look at instants on a fixed grid
// (20 Hz, as the coherence bench's grabber) and count those where the displays do
// not all show the same state — the AQUA paper's out-of-sync count, by sequence
// number instead of pixels. Pure logic, so its degenerate cases are unit tests.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bench/compare/results.hpp"

namespace aquapool::bench::compare {

struct SyncCount {
  std::size_t samples = 0;      // instants where every display showed some state
  std::size_t out_of_sync = 0;  // of those, instants where they differ
  std::size_t one_step = 0;     // ... by exactly one message
  std::size_t more_steps = 0;   // ... by two or more
  std::size_t missing = 0;      // instants where a display had shown nothing yet
};

// At each instant, a display shows the frame with the latest present_ns ≤ the
// instant. Throws std::invalid_argument for fewer than two displays or frames not in
// present order.
SyncCount sample_displays(const std::vector<std::vector<ShownFrame>>& displays, const std::vector<std::int64_t>& instants);

// `count` instants, one in each period_ns window from first_ns on, at a seeded
// pseudo-random place in its window. A 20 Hz grid against a 30 Hz writer and 60 Hz
// displays would only ever look at the same two phases of the cycle, so its count
// would say where those phases fall rather than how long the displays disagree; the
// same seed gives every compared system the same instants. Throws
// std::invalid_argument for a period ≤ 0.
std::vector<std::int64_t> jittered_instants(std::int64_t first_ns, std::int64_t period_ns, std::size_t count,
                                            std::uint32_t seed);

// Send-to-present latency of each state a display showed, in ms, taken at the first
// frame that showed it, over all displays (frames showing nothing are skipped).
std::vector<double> shown_latencies_ms(const std::vector<std::vector<ShownFrame>>& displays);

}  // namespace aquapool::bench::compare
