#pragma once
// locked: frames on the common grid of the server clock (locked_grid.hpp). A node
// takes the next slot T not yet passed, starts drawing up to one grid period before
// T, picks the newest state stamped ≤ T − D (D of the grid in force), and shows the
// frame at T. A node that finishes late shows the frame when it is ready (a missed
// present); the grid is chosen so that the slowest node seldom does.

#include "node/frame_clock.hpp"
#include "node/frame_scheduler.hpp"
#include "node/locked_grid.hpp"

namespace aquapool::node {

class LockedScheduler : public FrameScheduler {
 public:
  LockedScheduler(FrameClock& clock, const LockedGrid& grid);

  FramePlan begin_frame() override;
  std::int64_t end_frame(const FramePlan& plan) override;

 private:
  FrameClock& clock_;
  const LockedGrid& grid_;
  std::int64_t last_slot_ns_ = 0;
  std::uint64_t frame_ = 0;
};

}  // namespace aquapool::node
