#include "protocol/rate_grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aquapool::protocol {

namespace {

__extension__ typedef __int128 Wide;  // time × rate in mHz outgrows 64 bits after 2 days of uptime

// at(k) = k × multiple × 1e9 ns / rate = k × multiple × kScale / millihertz.
constexpr Wide kScale = 1'000'000'000'000;  // 1e9 ns a second × 1e3 mHz a hertz

// round(numerator / denominator) for a positive denominator, halves away from zero.
std::int64_t divide_rounded(Wide numerator, Wide denominator) {
  const Wide half = denominator / 2;
  return static_cast<std::int64_t>(numerator >= 0 ? (numerator + half) / denominator
                                                  : -((-numerator + half) / denominator));
}

}  // namespace

RateGrid::RateGrid(double rate_hz, std::uint32_t multiple)
    : millihertz_(std::isfinite(rate_hz) ? std::llround(rate_hz * 1000.0) : 0), multiple_(multiple) {
  if (millihertz_ <= 0 || multiple_ == 0) {
    throw std::invalid_argument("a rate grid needs a rate of at least 0.001 Hz and a multiple of at least 1, got " +
                                std::to_string(rate_hz) + " Hz × " + std::to_string(multiple));
  }
}

std::int64_t RateGrid::at(std::int64_t index) const {
  return divide_rounded(static_cast<Wide>(index) * multiple_ * kScale, millihertz_);
}

std::int64_t RateGrid::index_at_or_after(std::int64_t time_ns) const {
  const Wide per_index = static_cast<Wide>(multiple_) * kScale;
  const Wide scaled = static_cast<Wide>(time_ns) * millihertz_;
  // floor(scaled / per_index), then step to the first instant not before time_ns:
  // rounding moves an instant by less than a nanosecond, so one step either way.
  auto index = static_cast<std::int64_t>(scaled >= 0 ? scaled / per_index : -((-scaled + per_index - 1) / per_index));
  while (at(index) < time_ns) ++index;
  while (at(index - 1) >= time_ns) --index;
  return index;
}

}  // namespace aquapool::protocol
