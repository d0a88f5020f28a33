#include "node/locked_grid.hpp"

#include <algorithm>

#include "protocol/byte_io.hpp"
#include "protocol/error.hpp"

namespace aquapool::node {
namespace {

using protocol::ErrorCode;
using protocol::ProtocolError;

constexpr std::uint32_t kGridPlanSize = 64;

bool live_locked(const GridRule& rule, const NodeStatus& s, std::int64_t now_ns) {
  return s.sync == SyncMode::Locked && !s.stopped && s.written_at_ns >= now_ns - rule.live_within_ns;
}

}  // namespace

protocol::Bytes encode_grid_plan(const GridPlan& p) {
  protocol::Bytes out;
  protocol::ByteWriter w(out);
  w.integer(p.now.multiple);
  w.integer(p.now.lag_multiple);
  w.integer(p.next.multiple);
  w.integer(p.next.lag_multiple);
  w.integer(p.switch_at_ns);
  w.integer(p.planned_by);
  out.resize(kGridPlanSize);
  return out;
}

std::optional<GridPlan> decode_grid_plan(std::span<const std::byte> bytes) {
  if (unwritten_element(bytes, kGridPlanSize, "node-grid")) return std::nullopt;
  protocol::ByteReader r(bytes);
  GridPlan p;
  p.now.multiple = r.integer<std::uint32_t>("now.multiple");
  p.now.lag_multiple = r.integer<std::uint32_t>("now.lag_multiple");
  p.next.multiple = r.integer<std::uint32_t>("next.multiple");
  p.next.lag_multiple = r.integer<std::uint32_t>("next.lag_multiple");
  p.switch_at_ns = r.integer<std::int64_t>("switch_at_ns");
  p.planned_by = r.integer<std::uint32_t>("planned_by");
  constexpr std::uint32_t kMax = 600;  // ten seconds of display periods at 60 Hz
  const std::pair<const char*, std::uint32_t> multiples[] = {{"now.multiple", p.now.multiple},
                                                             {"now.lag_multiple", p.now.lag_multiple},
                                                             {"next.multiple", p.next.multiple},
                                                             {"next.lag_multiple", p.next.lag_multiple}};
  for (const auto& [field, value] : multiples) {
    if (value == 0 || value > kMax) {
      throw ProtocolError(ErrorCode::InvalidArgument, std::string("node-grid ") + field + ": " +
                                                          std::to_string(value) + " is not within 1.." +
                                                          std::to_string(kMax));
    }
  }
  return p;
}

Grid needed_grid(const GridRule& rule, std::span<const SlotStatus> statuses, std::int64_t now_ns) {
  Grid g;
  for (const auto& [slot, s] : statuses) {
    if (!live_locked(rule, s, now_ns)) continue;
    g.multiple = std::max(g.multiple, s.grid_multiple);
    g.lag_multiple = std::max(g.lag_multiple, s.lag_multiple);
  }
  return g;
}

std::optional<GridPlan> replan(const GridRule& rule, std::span<const SlotStatus> statuses,
                               const std::optional<GridPlan>& current, std::int64_t now_ns, std::uint32_t self) {
  std::optional<std::uint32_t> leader;
  for (const auto& [slot, s] : statuses) {
    if (live_locked(rule, s, now_ns) && (!leader || slot < *leader)) leader = slot;
  }
  if (leader != self) return std::nullopt;
  const Grid needed = needed_grid(rule, statuses, now_ns);
  const GridPlan plan = current.value_or(GridPlan{});
  if (plan.next == needed) return std::nullopt;
  if (current && now_ns < plan.switch_at_ns + rule.settle_ns) return std::nullopt;
  // Far enough ahead that the plan reaches every node first, the slowest included:
  // twice the longest update lag any live node saw in the last second.
  std::int64_t lag = 0;
  for (const auto& [slot, s] : statuses) {
    if (live_locked(rule, s, now_ns)) lag = std::max(lag, s.update_lag_max_ns);
  }
  GridPlan next;
  next.now = plan.next;  // the switch has passed: its grid is the one in force
  next.next = needed;
  next.switch_at_ns =
      protocol::RateGrid(rule.fps, needed.multiple).first_at_or_after(now_ns + std::max(rule.min_switch_delay_ns, 2 * lag));
  next.planned_by = self;
  return next;
}

GridDecision decision_of(const GridRule& rule, const Grid& grid) {
  GridDecision d;
  d.grid = grid;
  const protocol::RateGrid display(rule.fps);
  d.period_ns = display.span_ns(grid.multiple);
  // Whole display periods, each rounded up: never less than asked.
  const auto periods = [&](std::int64_t ns) { return static_cast<std::uint32_t>(display.index_at_or_after(ns)); };
  d.budget_periods = std::max(periods(rule.budget_ns), grid.multiple + std::max(periods(rule.budget_ns / 2), grid.lag_multiple));
  d.budget_ns = display.span_ns(d.budget_periods);
  return d;
}

void LockedGrid::on_plan(const GridPlan& plan) {
  std::lock_guard lock(mutex_);
  plan_ = plan;
}

GridSlot LockedGrid::next_slot(std::int64_t time_ns) const {
  std::lock_guard lock(mutex_);
  const GridDecision before = decision_of(rule_, plan_.now), after = decision_of(rule_, plan_.next);
  // A slot is a display instant; its T − D is the instant D periods before it.
  const auto slot_at = [&](std::int64_t display_index, const GridDecision& grid) {
    return GridSlot{display_.at(display_index), display_.at(display_index - grid.budget_periods), grid};
  };
  const auto first_on = [&](const GridDecision& grid, std::int64_t t) {
    return protocol::RateGrid(rule_.fps, grid.grid.multiple).index_at_or_after(t) * grid.grid.multiple;
  };
  if (time_ns >= plan_.switch_at_ns) return slot_at(first_on(after, time_ns), after);
  const std::int64_t index = first_on(before, time_ns);
  if (display_.at(index) >= plan_.switch_at_ns) return slot_at(display_.index_at_or_after(plan_.switch_at_ns), after);
  return slot_at(index, before);
}

}  // namespace aquapool::node
