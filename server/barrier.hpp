#pragma once
// Swap-barrier bookkeeping, without sockets or timers (barrier_service.hpp adds
// those). Members are sessions, named by their session id.
//
// A frame of a group is released once `expected` members have arrived for it (the
// first arrival's `expected` counts), with the smallest version the members reported:
// the one they all hold. A member that leaves is subtracted from what
// the group's barriers wait for, until a new member joins in its place, so a crashed
// node delays nobody and a restarted one is waited for again. A barrier still
// waiting `timeout` after its first arrival is released with whoever arrived, and
// the members that did not arrive are lapsed: no later frame waits for them (a hung
// node costs one timeout, not one per frame) until they arrive again, which
// re-admits them.
// Frames must increase within a group: an arrival for a frame that was already
// released is released at once, as the group's newest released frame with the
// version that frame drew, which tells a member that fell behind (or restarted)
// where the group is and what it shows.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace aquapool::server {

using MemberId = std::uint64_t;
using BarrierClock = std::chrono::steady_clock;

struct BarrierReleaseEvent {
  std::string group;
  std::uint64_t frame = 0;
  std::vector<MemberId> members;  // the members that arrived, in arrival order
  std::uint64_t version = 0;      // the smallest version they reported
  std::uint32_t expected = 0;
  bool timed_out = false;
};

class BarrierBoard {
 public:
  explicit BarrierBoard(BarrierClock::duration timeout) : timeout_(timeout) {}

  // Arriving twice for the same frame counts once. expected must be at least 1.
  std::vector<BarrierReleaseEvent> arrive(MemberId member, std::string_view group, std::uint64_t frame,
                                          std::uint64_t version, std::uint32_t expected,
                                          BarrierClock::time_point now);
  std::vector<BarrierReleaseEvent> remove_member(MemberId member);
  std::vector<BarrierReleaseEvent> expire(BarrierClock::time_point now);

  std::optional<BarrierClock::time_point> next_deadline() const;
  std::size_t pending_count() const;

 private:
  struct Pending {
    std::uint32_t expected = 0;
    std::vector<MemberId> arrived;
    std::uint64_t min_version = 0;
    BarrierClock::time_point deadline;
  };
  struct Group {
    std::set<MemberId> members;
    std::uint32_t lost = 0;  // members gone and not yet replaced
    std::optional<std::uint64_t> last_released;
    std::uint64_t last_version = 0;  // the version the newest released frame drew
    std::map<std::uint64_t, Pending> pending;
  };

  static void lapse_absent(Group& group, const Pending& pending);
  void release_ready(const std::string& name, Group& group, std::vector<BarrierReleaseEvent>& out);
  static BarrierReleaseEvent release(const std::string& name, Group& group, std::uint64_t frame, bool timed_out);

  BarrierClock::duration timeout_;
  std::map<std::string, Group, std::less<>> groups_;
};

}  // namespace aquapool::server
