#pragma once
// Locked mode's common grid (docs/SYNC.md, "locked"). Frames are presented at slots
// of the server clock, every m-th instant of the display rate (protocol/rate_grid.hpp)
// so that the slowest live node makes every slot, and they draw the state stamped a
// budget D before the slot, so that the state has reached every node. D is a whole
// number of display periods: T − D is itself a display instant, and a commit on a rate
// that divides the display's falls exactly on it and is drawn.
//
// One live node — the locked node of the lowest status slot — writes the grid plan
// to the node-grid pool: the grid in force, the grid to come and the slot it starts
// at, far enough ahead that every node holds the plan by then. Every node reads its
// slots from the newest plan it holds. A plan is replaced only after its switch has
// passed, so the newest plan alone says the grid for every instant from now on: a
// node that missed a plan (a coalesced update, a late subscription) still agrees.
//
// No sockets and no clock: times are server-clock ns passed in.

#include <cstdint>
#include <mutex>
#include <optional>
#include <span>

#include "node/node_status.hpp"
#include "protocol/rate_grid.hpp"

namespace aquapool::node {

inline constexpr std::string_view kNodeGridPool = protocol::kNodeGridPool;

struct GridRule {
  double fps = 60;                              // the display rate: the base grid
  std::int64_t budget_ns = 50'000'000;          // D as configured
  std::int64_t min_switch_delay_ns = 500'000'000;  // a plan's switch at least this far ahead
  std::int64_t live_within_ns = 3'000'000'000;  // a status older than this is a dead node's
  std::int64_t settle_ns = 1'000'000'000;       // a switch stands this long before the next plan
};

// A grid: its period and the D it draws with, as whole numbers of display periods.
struct Grid {
  std::uint32_t multiple = 1;      // the period: multiple × the display period
  std::uint32_t lag_multiple = 1;  // the slowest node's update lag, in display periods

  bool operator==(const Grid&) const = default;
};

// What the node-grid pool holds: before switch_at the grid `now`, from it on `next`.
struct GridPlan {
  Grid now, next;
  std::int64_t switch_at_ns = 0;  // server clock, a slot of `next`
  std::uint32_t planned_by = 0;   // the status slot of the node that wrote it

  bool operator==(const GridPlan&) const = default;
};

protocol::Bytes encode_grid_plan(const GridPlan& plan);
// nullopt for a pool never written (all zero); ProtocolError naming the field else.
std::optional<GridPlan> decode_grid_plan(std::span<const std::byte> bytes);

struct SlotStatus {
  std::uint32_t slot = 0;
  NodeStatus status;
};

// The grid the live locked nodes need: the largest grid and lag multiples among them.
Grid needed_grid(const GridRule& rule, std::span<const SlotStatus> statuses, std::int64_t now_ns);

// The leader's step, for the node at status slot `self`: the plan to write now, or
// nullopt when this node is not the leader, the plan in the pool already leads to
// the grid needed, or its switch has not stood long enough.
std::optional<GridPlan> replan(const GridRule& rule, std::span<const SlotStatus> statuses,
                               const std::optional<GridPlan>& current, std::int64_t now_ns, std::uint32_t self);

struct GridDecision {
  Grid grid;
  std::int64_t period_ns = 0;  // nominal (the grid's own instants are exact)
  // D in force, in display periods: a frame at slot T draws the newest state stamped
  // ≤ T − D. A draw starts up to one period before T, and by then the state must be
  // there: D is at least the configured D, and a period plus the larger of D/2 and the
  // slowest live node's update lag.
  std::uint32_t budget_periods = 0;
  std::int64_t budget_ns = 0;  // the same D in ns

  bool operator==(const GridDecision&) const = default;
};

GridDecision decision_of(const GridRule& rule, const Grid& grid);

struct GridSlot {
  std::int64_t time_ns = 0;
  std::int64_t stamp_limit_ns = 0;  // T − D: the state drawn is the newest stamped ≤ this
  GridDecision grid;
};

// The newest plan one node holds. Thread-safe: the pool's update callback feeds it,
// the render thread asks it for slots.
class LockedGrid {
 public:
  explicit LockedGrid(GridRule rule) : rule_(rule), display_(rule.fps) {}

  void on_plan(const GridPlan& plan);
  // The first slot at or after `time_ns`, with the grid it lies on.
  GridSlot next_slot(std::int64_t time_ns) const;
  const GridRule& rule() const { return rule_; }

 private:
  GridRule rule_;
  protocol::RateGrid display_;
  mutable std::mutex mutex_;
  GridPlan plan_;  // before any: the display's own grid
};

}  // namespace aquapool::node
