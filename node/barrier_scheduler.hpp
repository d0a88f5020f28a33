#pragma once
// barrier: agree, draw, meet, swap. Each frame a member first arrives at the group's
// barrier with the newest version it holds; the release names the version every
// member holds, and the member draws it. Then it arrives at the swap barrier
// (`<group>-swap`) with the frame drawn; that release comes once every live member
// has drawn the frame and carries one present time for all. No member shows a frame
// before the slowest has finished drawing it: a slow member slows the group and
// never makes a display disagree. The frames are paced to the refresh rate.
//
// A member that restarts while the group runs is released at once with the group's
// frame number and takes it up (server/barrier.hpp), so its next arrival meets the
// others.

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "node/frame_clock.hpp"
#include "node/frame_scheduler.hpp"
#include "protocol/messages.hpp"

namespace aquapool::node {

// Arrives at a barrier and waits at most the timeout for its release.
using MeetBarrier =
    std::function<std::optional<protocol::BarrierRelease>(const protocol::BarrierArrive&, std::chrono::milliseconds)>;

struct BarrierSettings {
  std::string group = "frame";
  std::uint32_t members = 2;
  std::chrono::milliseconds timeout{1000};
  std::int64_t period_ns = 16'666'667;  // the pace: at most one frame a period
};

class BarrierScheduler : public FrameScheduler {
 public:
  // `history` is the data pool whose version the members agree on (null: none).
  BarrierScheduler(FrameClock& clock, const StateHistory* history, MeetBarrier meet, BarrierSettings settings);

  FramePlan begin_frame() override;
  std::int64_t end_frame(const FramePlan& plan) override;

  static std::string swap_group(const std::string& group) { return group + "-swap"; }

 private:
  FrameClock& clock_;
  const StateHistory* history_;
  MeetBarrier meet_;
  BarrierSettings settings_;
  std::int64_t next_local_ns_ = 0;
  bool started_ = false;
  std::uint64_t frame_ = 0;
};

}  // namespace aquapool::node
