#include "node/free_scheduler.hpp"

namespace aquapool::node {

FreeScheduler::FreeScheduler(FrameClock& clock, std::int64_t period_ns, std::int64_t phase_ns)
    : clock_(clock), period_ns_(period_ns), phase_ns_(phase_ns) {}

FramePlan FreeScheduler::begin_frame() {
  const std::int64_t now = clock_.local_now_ns();
  if (!started_) {
    next_local_ns_ = now + phase_ns_;
    started_ = true;
  } else if (next_local_ns_ < now - period_ns_) {
    next_local_ns_ = now;  // a node that fell behind takes up the pace from here, without a burst
  }
  clock_.sleep_until_local(next_local_ns_);
  const std::int64_t start = next_local_ns_;
  next_local_ns_ += period_ns_;
  FramePlan plan;
  plan.frame = frame_++;
  plan.grid_period_ns = period_ns_;
  plan.start_local_ns = start;
  return plan;
}

std::int64_t FreeScheduler::end_frame(const FramePlan&) { return 0; }

}  // namespace aquapool::node
