#include "node/barrier_scheduler.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

namespace aquapool::node {

BarrierScheduler::BarrierScheduler(FrameClock& clock, const StateHistory* history, MeetBarrier meet,
                                   BarrierSettings settings)
    : clock_(clock), history_(history), meet_(std::move(meet)), settings_(std::move(settings)) {}

FramePlan BarrierScheduler::begin_frame() {
  const std::int64_t now = clock_.local_now_ns();
  if (!started_ || next_local_ns_ < now - settings_.period_ns) next_local_ns_ = now;
  started_ = true;
  clock_.sleep_until_local(next_local_ns_);
  next_local_ns_ += settings_.period_ns;

  const auto held = history_ ? history_->newest() : nullptr;
  const std::uint64_t held_version = held ? held->version : 0;
  FramePlan plan;
  plan.grid_period_ns = settings_.period_ns;
  const auto release = meet_({settings_.group, frame_, held_version, settings_.members}, settings_.timeout);
  if (release) {
    frame_ = std::max(frame_, release->frame);
    plan.pick = {StatePick::Rule::AtVersion, 0, release->version};
  } else {
    spdlog::warn("node: barrier '{}' frame {} not released in {} ms", settings_.group, frame_,
                 settings_.timeout.count());
    plan.pick = {StatePick::Rule::AtVersion, 0, held_version};
  }
  plan.frame = frame_;
  plan.start_local_ns = clock_.local_now_ns();  // drawing waits for the release, not for a wake-up
  return plan;
}

std::int64_t BarrierScheduler::end_frame(const FramePlan& plan) {
  frame_ = plan.frame + 1;
  const auto release = meet_({swap_group(settings_.group), plan.frame, 0, settings_.members}, settings_.timeout);
  if (!release) {
    spdlog::warn("node: swap barrier '{}' frame {} not released in {} ms", swap_group(settings_.group), plan.frame,
                 settings_.timeout.count());
    return 0;
  }
  // Released as a later frame: this member fell behind the group (or rejoined) and
  // takes up its numbering; the frame it drew is shown when ready.
  if (release->frame > plan.frame) {
    frame_ = release->frame + 1;
    return 0;
  }
  return release->present_at_ns == 0 ? 0 : clock_.to_local(release->present_at_ns);
}

}  // namespace aquapool::node
