#pragma once
// A window of recent durations — a node's frame times, its updates' lag — with their
// p95 over the last second, and the whole number of display periods a duration
// asks for in locked mode.

#include <cstdint>
#include <deque>

namespace aquapool::node {

class DurationWindow {
 public:
  explicit DurationWindow(std::int64_t window_ns = 1'000'000'000) : window_ns_(window_ns) {}

  // Something that took `duration_ns` and ended at `end_ns` (any one clock).
  void add(std::int64_t end_ns, std::int64_t duration_ns);
  // The 95th percentile (nearest rank) of the durations in the window; 0 before any.
  std::int64_t p95_ns() const;
  // The longest in the window; 0 before any.
  std::int64_t max_ns() const;

 private:
  struct Sample {
    std::int64_t end_ns, duration_ns;
  };
  std::int64_t window_ns_;
  std::deque<Sample> samples_;
};

// The smallest multiple m of `base_period_ns` that holds `p95_ns` with half to spare
// (a p95 leaves one frame in twenty slower, and a busy host's tail is long).
// Hysteresis against flapping at a boundary: from `current`, the multiple grows as
// soon as it is needed, and shrinks only once one less would hold twice the p95.
std::uint32_t needed_multiple(std::int64_t p95_ns, std::int64_t base_period_ns, std::uint32_t current);

// Locked mode's grid multiple for one node: needed_multiple of its frame times' p95,
// and at least enough periods to hold its slowest frame of the last second. A locked
// frame longer than its grid period is shown late, alone, and the tail a p95 leaves
// out is where a busy host's late frames are (Test S: 30 nodes on two cores).
std::uint32_t grid_multiple_for(std::int64_t p95_ns, std::int64_t longest_ns, std::int64_t base_period_ns,
                                std::uint32_t current);

}  // namespace aquapool::node
