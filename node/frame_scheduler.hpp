#pragma once
// When a node draws each frame, which state it draws and when the frame is shown:
// one scheduler per sync mode (docs/SYNC.md). The render loop asks begin_frame()
// (which waits until the frame may be drawn), draws what the plan picks, then asks
// end_frame() for the frame's present time (which may wait for the other members).
// Schedulers use no sockets and no GL; time comes from an injected FrameClock, so
// tests/node/ runs them on synthetic timelines.

#include <cstdint>
#include <memory>

#include "node/state_history.hpp"

namespace aquapool::node {

// Which version of the state a frame draws.
struct StatePick {
  enum class Rule { Newest, StampedBefore, AtVersion };
  Rule rule = Rule::Newest;
  std::int64_t stamp_limit_ns = 0;  // StampedBefore: the newest stamped ≤ this (server clock)
  std::uint64_t version = 0;        // AtVersion: the newest ≤ this

  PoolVersionPtr from(const StateHistory& history) const;
};

struct FramePlan {
  std::uint64_t frame = 0;  // the frame number, common to the members in barrier mode
  StatePick pick;
  // Server clock: when the frame is due, known before drawing (locked), else 0.
  std::int64_t present_server_ns = 0;
  std::int64_t grid_period_ns = 0;  // the grid or pace the frame is on (0: none)
  std::int64_t budget_ns = 0;       // locked: the D of the grid in force
  // Local clock: when the frame was due to start drawing. A node's frame time runs
  // from here, so a wake-up that came late on a busy host counts against it.
  std::int64_t start_local_ns = 0;
};

class FrameScheduler {
 public:
  virtual ~FrameScheduler() = default;
  // Waits until the next frame may be drawn, and says what it draws.
  virtual FramePlan begin_frame() = 0;
  // The frame is drawn and ready now. Returns the local time at which it is shown, 0 for "as soon as it is ready"; may wait first (barrier).
  virtual std::int64_t end_frame(const FramePlan& plan) = 0;
};

}  // namespace aquapool::node
