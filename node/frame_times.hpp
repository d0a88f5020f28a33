#pragma once
// A node's recent frame times — the p95 of the draws of the last second — and the
// grid multiple it asks for in locked mode: how many display periods its frames need.

#include <cstdint>
#include <deque>

namespace aquapool::node {

class FrameTimes {
 public:
  explicit FrameTimes(std::int64_t window_ns = 1'000'000'000) : window_ns_(window_ns) {}

  // A frame that took `draw_ns`, finished at `end_ns` (any one clock).
  void add(std::int64_t end_ns, std::int64_t draw_ns);
  // The 95th percentile (nearest rank) of the draws in the window; 0 before any.
  std::int64_t p95_ns() const;

 private:
  struct Sample {
    std::int64_t end_ns, draw_ns;
  };
  std::int64_t window_ns_;
  std::deque<Sample> samples_;
};

// The smallest multiple m of `base_period_ns` that holds frames of `p95_ns` with a
// quarter to spare. Hysteresis against flapping at a boundary: from `current`, the
// multiple grows as soon as the frames need it, and shrinks only once one less would
// hold them with half to spare.
std::uint32_t needed_multiple(std::int64_t p95_ns, std::int64_t base_period_ns, std::uint32_t current);

}  // namespace aquapool::node
