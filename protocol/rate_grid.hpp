#pragma once
// The instants of a rate on the steady clock: the k-th at exactly k / rate seconds
// (k counted from the clock's zero), rounded to the nanosecond. Each instant is
// computed from k, never by adding a rounded period, so grids whose rates divide one
// another meet exactly: every 30 Hz commit of the animator falls on an even 60 Hz
// slot of a locked node, not a nanosecond beside it (16,666,666 ns added up drifts a
// nanosecond a frame, an hour's uptime puts the grids 0.2 ms apart, and a commit due
// at a slot's "T − D" would then miss it and show a period older). Rates are held in
// millihertz, so 59.94 Hz is exact too.
//
// Used by the animator (when to commit) and by locked nodes (when to present).

#include <cstdint>

namespace aquapool::protocol {

class RateGrid {
 public:
  // Every `multiple`-th instant of `rate_hz` (> 0): a grid of rate_hz / multiple.
  explicit RateGrid(double rate_hz, std::uint32_t multiple = 1);

  std::int64_t at(std::int64_t index) const;
  // The index of the first instant at or after `time_ns`.
  std::int64_t index_at_or_after(std::int64_t time_ns) const;
  std::int64_t first_at_or_after(std::int64_t time_ns) const { return at(index_at_or_after(time_ns)); }
  // The span of `count` periods, as exactly as the instants (at(count) − at(0)).
  std::int64_t span_ns(std::int64_t count) const { return at(count); }

 private:
  std::int64_t millihertz_;
  std::uint32_t multiple_;
};

}  // namespace aquapool::protocol
