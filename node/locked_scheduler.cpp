#include "node/locked_scheduler.hpp"

#include <algorithm>

namespace aquapool::node {

LockedScheduler::LockedScheduler(FrameClock& clock, const LockedGrid& grid) : clock_(clock), grid_(grid) {}

FramePlan LockedScheduler::begin_frame() {
  // The next slot not yet passed, never one already shown. A node that cannot draw
  // the frame in time still takes it and shows it late: a late frame disagrees with
  // the others for its lateness, a skipped slot for a whole period. The grid is
  // chosen so that the slowest node is seldom late (locked_grid.hpp).
  constexpr std::int64_t kWakeUpNs = 1'000'000;  // the sleep's own lateness
  const std::int64_t now = clock_.server_now_ns();
  const GridSlot slot = grid_.next_slot(std::max(now + kWakeUpNs, last_slot_ns_ + 1));
  last_slot_ns_ = slot.time_ns;
  // Drawing starts up to one grid period ahead: the whole period is the frame's to
  // draw in, and the state it picks (stamped a grid's D before the slot) is there by
  // then, D being at least a period and half the configured D (locked_grid.hpp).
  const std::int64_t start = std::max(clock_.local_now_ns(), clock_.to_local(slot.time_ns - slot.grid.period_ns));
  clock_.sleep_until_local(start);
  FramePlan plan;
  plan.start_local_ns = start;
  plan.frame = frame_++;
  plan.pick = {StatePick::Rule::StampedBefore, slot.stamp_limit_ns, 0};
  plan.present_server_ns = slot.time_ns;
  plan.grid_period_ns = slot.grid.period_ns;
  plan.budget_ns = slot.grid.budget_ns;
  return plan;
}

std::int64_t LockedScheduler::end_frame(const FramePlan& plan) {
  return clock_.to_local(plan.present_server_ns);
}

}  // namespace aquapool::node
