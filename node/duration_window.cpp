#include "node/duration_window.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace aquapool::node {

void DurationWindow::add(std::int64_t end_ns, std::int64_t duration_ns) {
  samples_.push_back({end_ns, duration_ns});
  while (!samples_.empty() && samples_.front().end_ns <= end_ns - window_ns_) samples_.pop_front();
}

std::int64_t DurationWindow::p95_ns() const {
  if (samples_.empty()) return 0;
  std::vector<std::int64_t> draws;
  draws.reserve(samples_.size());
  for (const auto& s : samples_) draws.push_back(s.duration_ns);
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(draws.size()))) - 1;
  std::nth_element(draws.begin(), draws.begin() + static_cast<std::ptrdiff_t>(rank), draws.end());
  return draws[rank];
}

std::int64_t DurationWindow::max_ns() const {
  std::int64_t longest = 0;
  for (const auto& s : samples_) longest = std::max(longest, s.duration_ns);
  return longest;
}

std::uint32_t needed_multiple(std::int64_t p95_ns, std::int64_t base_period_ns, std::uint32_t current) {
  constexpr double kGrowMargin = 1.5, kShrinkMargin = 2.0;
  const auto fits = [&](std::uint32_t m, double margin) {
    return static_cast<double>(p95_ns) * margin <= static_cast<double>(m) * static_cast<double>(base_period_ns);
  };
  std::uint32_t m = std::max<std::uint32_t>(current, 1);
  while (!fits(m, kGrowMargin)) ++m;
  while (m > 1 && fits(m - 1, kShrinkMargin)) --m;
  return m;
}

std::uint32_t grid_multiple_for(std::int64_t p95_ns, std::int64_t longest_ns, std::int64_t base_period_ns,
                                std::uint32_t current) {
  std::uint32_t m = needed_multiple(p95_ns, base_period_ns, current);
  while (longest_ns > static_cast<std::int64_t>(m) * base_period_ns) ++m;
  return m;
}

}  // namespace aquapool::node
