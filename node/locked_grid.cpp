#include "node/locked_grid.hpp"

#include <algorithm>
#include <iterator>

namespace aquapool::node {
namespace {

std::int64_t ceil_to(std::int64_t t, std::int64_t period) {
  const std::int64_t q = t / period;
  const std::int64_t s = q * period;
  return s >= t ? s : s + period;
}

GridDecision grid_of(const GridRule& rule, std::uint32_t multiple, std::int64_t switch_at_ns) {
  GridDecision d;
  d.multiple = multiple;
  d.period_ns = rule.base_period_ns * multiple;
  d.budget_ns = std::max(rule.budget_ns, d.period_ns + rule.budget_ns / 2);
  d.switch_at_ns = switch_at_ns;
  return d;
}

}  // namespace

GridDecision decide_grid(const GridRule& rule, std::span<const NodeStatus> statuses, std::int64_t commit_time_ns) {
  std::uint32_t multiple = 1;
  for (const auto& s : statuses) {
    const bool live = !s.stopped && s.written_at_ns >= commit_time_ns - rule.live_within_ns;
    if (live && s.sync == SyncMode::Locked) multiple = std::max(multiple, s.grid_multiple);
  }
  const std::int64_t period = rule.base_period_ns * multiple;
  return grid_of(rule, multiple, ceil_to(commit_time_ns + rule.switch_delay_ns, period));
}

LockedGrid::LockedGrid(GridRule rule) : rule_(rule) {}

GridDecision LockedGrid::initial() const { return grid_of(rule_, 1, 0); }

void LockedGrid::on_status(std::span<const NodeStatus> statuses, std::int64_t commit_time_ns) {
  const GridDecision d = decide_grid(rule_, statuses, commit_time_ns);
  std::lock_guard lock(mutex_);
  // The grid in force just before the switch: a decision that keeps it changes nothing.
  auto after = decisions_.lower_bound(d.switch_at_ns);
  const GridDecision before = after == decisions_.begin() ? initial() : std::prev(after)->second;
  // A later status reversing a pending switch replaces it: decisions are kept in
  // switch order, and one never takes effect behind a later one's back.
  decisions_.erase(after, decisions_.end());
  if (before.multiple != d.multiple) decisions_.emplace(d.switch_at_ns, d);
  // Switches long past are history once a later one is in force too.
  constexpr std::int64_t kKeepNs = 10'000'000'000;
  while (decisions_.size() > 1 && std::next(decisions_.begin())->first < commit_time_ns - kKeepNs) {
    decisions_.erase(decisions_.begin());
  }
}

GridSlot LockedGrid::next_slot(std::int64_t time_ns) const {
  std::lock_guard lock(mutex_);
  auto next = decisions_.upper_bound(time_ns);
  const GridDecision current = next == decisions_.begin() ? initial() : std::prev(next)->second;
  const std::int64_t slot = ceil_to(time_ns, current.period_ns);
  if (next != decisions_.end() && slot >= next->first) return {next->first, next->second};
  return {slot, current};
}

}  // namespace aquapool::node
