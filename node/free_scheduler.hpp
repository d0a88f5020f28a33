#pragma once
// free: the node paces itself to its refresh rate on its own clock, from a start
// phase of its own, draws the newest state it holds and shows each frame when drawn.

#include "node/frame_clock.hpp"
#include "node/frame_scheduler.hpp"

namespace aquapool::node {

class FreeScheduler : public FrameScheduler {
 public:
  // The first frame starts `phase_ns` (0 … one period) after the first call.
  FreeScheduler(FrameClock& clock, std::int64_t period_ns, std::int64_t phase_ns);

  FramePlan begin_frame() override;
  std::int64_t end_frame(const FramePlan& plan) override;

 private:
  FrameClock& clock_;
  std::int64_t period_ns_, phase_ns_;
  std::int64_t next_local_ns_ = 0;
  bool started_ = false;
  std::uint64_t frame_ = 0;
};

}  // namespace aquapool::node
