#pragma once
// Locked mode's common grid (docs/SYNC.md, "locked"). Frames are presented at slots
// of the server clock, multiples of a grid period that is a whole number of display
// periods, so that the slowest live node makes every slot. Every node derives the
// grid from the same node-status versions by the same rule — no node decides for the
// others — and a change takes effect at a slot agreed from the version's commit
// stamp, far enough ahead that every node holds that version by then: no two nodes
// are on different grids at the same instant.
//
// No sockets and no clock: times are server-clock ns passed in.

#include <cstdint>
#include <map>
#include <mutex>
#include <span>

#include "node/node_status.hpp"

namespace aquapool::node {

struct GridRule {
  std::int64_t base_period_ns = 16'666'667;  // 1/fps
  std::int64_t budget_ns = 50'000'000;       // D as configured
  std::int64_t switch_delay_ns = 300'000'000;
  std::int64_t live_within_ns = 3'000'000'000;  // a status older than this is a dead node's
};

struct GridDecision {
  std::int64_t switch_at_ns = 0;  // the first slot on this grid, a multiple of period_ns
  std::uint32_t multiple = 1;
  std::int64_t period_ns = 0;     // multiple × the display period
  // D in force: a frame at slot T draws the newest state stamped ≤ T − D. It grows
  // with the period so that a draw started up to one period ahead still leaves D/2
  // for the state to arrive.
  std::int64_t budget_ns = 0;

  bool operator==(const GridDecision&) const = default;
};

// The grid that a node-status version committed at `commit_time_ns` asks for: the
// largest grid_multiple among the live locked nodes (1 if there is none), from the
// first slot of that grid at least switch_delay after the commit.
GridDecision decide_grid(const GridRule& rule, std::span<const NodeStatus> statuses, std::int64_t commit_time_ns);

struct GridSlot {
  std::int64_t time_ns = 0;
  GridDecision grid;
};

// The grid's history as one node learns it. Thread-safe: the status callback feeds
// it, the render thread asks it for slots.
class LockedGrid {
 public:
  explicit LockedGrid(GridRule rule);

  void on_status(std::span<const NodeStatus> statuses, std::int64_t commit_time_ns);
  // The first slot at or after `time_ns`, with the grid it lies on.
  GridSlot next_slot(std::int64_t time_ns) const;
  const GridRule& rule() const { return rule_; }

 private:
  GridDecision initial() const;
  GridRule rule_;
  mutable std::mutex mutex_;
  std::map<std::int64_t, GridDecision> decisions_;  // by switch time
};

}  // namespace aquapool::node
