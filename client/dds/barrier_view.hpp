#pragma once
// One member's view of a swap-barrier group over DDS (docs/DDS.md, "Barrier and clock
// without a server"). There is no server to decide the release: every member sees
// every member's arrivals and decides for itself by the same rule, so no member is
// special and none is a single point of failure. Pure logic, no DDS: the transport
// feeds it the arrival samples (its own included) and asks it whether a frame is
// released.
//
// The rule mirrors server/barrier.hpp. A frame F is released once every live member
// this member knows of has arrived at F or later and it knows of `expected` members
// in all: those alive, those that left (their participant is gone) and those lapsed
// (did not arrive within a timeout) are all counted towards the group's size, so a
// member that left is not waited for, and a new member joining in its place is. A
// member that left after arriving at F still counts as arrived, with its version: the
// members that released F before it left counted it too. A member is at most one
// frame ahead of the group, so a member seen at a frame after F has seen F released:
// F is released for this member too (that is also how a restarted member, counting
// from 0, learns where the group is). A timeout lapses whoever did not arrive, and
// stops waiting for members expected but never seen until as many join; this
// member's next arrivals say whom it lapsed, so the others stop waiting for them at
// once rather than after a timeout of their own. A lapsed member's next arrival
// re-admits it. Arrivals also say how the member's previous frame was released; a
// member that learns of a release from one ahead of it takes that release's version,
// so all draw the same state.
//
// The release also names when to present the frame, the same instant for every
// member that counted the same arrivals: the latest of their arrival stamps plus the
// lead the view was made with. The stamps are on the group's time base (the clock
// reference's, as each member estimates it), so the members need not agree on when
// they decided, only on whom they counted. A release after a timeout has no common
// instant (present_at_ns 0): each member decides it on its own, late.
//
// Not thread-safe; the owner serialises access.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace aquapool::client::dds {

struct BarrierLapse {
  std::string member;
  std::uint64_t frame = 0;  // the frame it did not arrive at

  bool operator==(const BarrierLapse&) const = default;
};

struct BarrierDecision {
  std::uint64_t frame = 0;    // the frame released: the asked one, or the group's newer one
  std::uint64_t version = 0;  // the smallest version the counted members reported for it
  std::uint32_t members = 0;  // the members counted as arrived
  bool timed_out = false;
  std::int64_t present_at_ns = 0;  // group time base; 0: present when decided

  bool operator==(const BarrierDecision&) const = default;
};

struct BarrierArrivalSample {
  std::string member;
  std::uint64_t frame = 0;
  std::uint64_t version = 0;
  std::uint32_t expected = 0;
  std::int64_t arrived_at_ns = 0;           // on the group's time base
  std::vector<BarrierLapse> lapsed;         // whom the member no longer waited for
  std::optional<BarrierDecision> released;  // the member's previous release
};

class BarrierView {
 public:
  // `present_lead_ns`: how long after the last counted arrival a release's frame is
  // presented (covers the arrival's delivery to every member and their waking up).
  explicit BarrierView(std::string self, std::int64_t present_lead_ns = 0)
      : self_(std::move(self)), present_lead_ns_(present_lead_ns) {}

  // Arrival samples in any order and any number of times (a replay counts once).
  void arrival(const BarrierArrivalSample& sample);
  // The member's participant left the domain (no live writer for its arrivals).
  void gone(const std::string& member);
  // The member fell silent (no heartbeat): if it is live and has not arrived at
  // `frame`, it is lapsed as a timeout would lapse it — not waited for until it
  // arrives again. Returns whether it was.
  bool lapse_if_behind(const std::string& member, std::uint64_t frame);

  // Whether this member's arrival at `frame` (already fed in) is released.
  std::optional<BarrierDecision> decide(std::uint64_t frame) const;
  // The timeout of `frame` passed: lapses the members that have not arrived, then
  // releases with whoever did.
  BarrierDecision expire(std::uint64_t frame);

  // The members this member currently does not wait for, for its next arrival sample.
  std::vector<BarrierLapse> lapsed() const;

 private:
  enum class State { Live, Lapsed, Gone };
  struct Member {
    State state = State::Live;
    std::uint64_t latest = 0;
    std::uint64_t lapsed_at = 0;
    struct Arrived {
      std::uint64_t version = 0;
      std::int64_t at_ns = 0;
    };
    std::map<std::uint64_t, Arrived> arrivals;  // by frame, the newest few
    std::optional<BarrierDecision> released;          // as its newest arrival said
  };

  void lapse(Member& member, std::uint64_t frame);
  // The members that arrived at `frame` or later (the gone ones too), the smallest of
  // their versions for it, and the present time from the latest of their stamps.
  BarrierDecision count(std::uint64_t frame) const;

  std::string self_;
  std::int64_t present_lead_ns_;
  std::map<std::string, Member> members_;
  std::uint32_t waived_ = 0;  // members expected but never seen that a timeout stopped waiting for
  std::uint32_t expected_ = 0;  // from this member's own newest arrival
};

}  // namespace aquapool::client::dds
