#include "client/dds/barrier_view.hpp"

#include <algorithm>

namespace aquapool::client::dds {

namespace {
// Enough frames of each member's arrivals for the frame being decided: no live
// member is more than one frame ahead of another.
constexpr std::size_t kArrivalsKept = 8;
}  // namespace

void BarrierView::arrival(const BarrierArrivalSample& sample) {
  auto [it, created] = members_.try_emplace(sample.member);
  Member& member = it->second;
  if (created) {
    if (waived_ > 0) --waived_;  // one of those never seen has joined after all
  } else if (member.state == State::Lapsed && sample.frame > member.latest) {
    member.state = State::Live;  // arrived again: re-admitted
  }
  if (sample.frame >= member.latest && sample.released) member.released = sample.released;
  member.latest = std::max(member.latest, sample.frame);
  member.arrivals[sample.frame] = {sample.version, sample.arrived_at_ns};
  while (member.arrivals.size() > kArrivalsKept) member.arrivals.erase(member.arrivals.begin());
  if (sample.member == self_) expected_ = sample.expected;

  for (const auto& declared : sample.lapsed) {
    if (declared.member == self_) continue;
    const auto found = members_.find(declared.member);
    // An arrival newer than the lapse means the member came back since.
    if (found != members_.end() && found->second.state == State::Live && found->second.latest < declared.frame) {
      lapse(found->second, declared.frame);
    }
  }
}

void BarrierView::gone(const std::string& member) {
  if (const auto found = members_.find(member); found != members_.end()) found->second.state = State::Gone;
}

bool BarrierView::lapse_if_behind(const std::string& member, std::uint64_t frame) {
  const auto found = members_.find(member);
  if (found == members_.end() || member == self_ || found->second.state != State::Live ||
      found->second.latest >= frame) {
    return false;
  }
  lapse(found->second, frame);
  return true;
}

std::optional<BarrierDecision> BarrierView::decide(std::uint64_t frame) const {
  std::uint64_t ahead = frame;
  bool waiting = false;
  for (const auto& [name, member] : members_) {
    if (member.state != State::Live) continue;
    if (name != self_) ahead = std::max(ahead, member.latest);
    if (member.latest < frame) waiting = true;
  }
  auto decision = count(frame);
  if (ahead > frame) {
    // Someone is past `frame`, so it was released; the group's newest released frame
    // is the one before where the furthest member waits. Whoever released that one
    // says with which version.
    decision.frame = ahead - 1;
    for (const auto& [name, member] : members_) {
      if (name != self_ && member.state == State::Live && member.released &&
          member.released->frame == decision.frame) {
        return BarrierDecision{decision.frame, member.released->version, member.released->members, false,
                               member.released->present_at_ns};
      }
    }
    decision.present_at_ns = 0;  // behind, and not told when the others present: at once
    return decision;
  }
  if (!waiting && members_.size() + waived_ >= expected_) return decision;
  return std::nullopt;
}

BarrierDecision BarrierView::expire(std::uint64_t frame) {
  for (auto& [name, member] : members_) {
    if (member.state == State::Live && member.latest < frame) lapse(member, frame);
  }
  const auto known = static_cast<std::uint32_t>(members_.size());
  if (expected_ > known + waived_) waived_ = expected_ - known;
  auto decision = count(frame);
  decision.timed_out = true;
  decision.present_at_ns = 0;
  return decision;
}

std::vector<BarrierLapse> BarrierView::lapsed() const {
  std::vector<BarrierLapse> out;
  for (const auto& [name, member] : members_) {
    if (member.state == State::Lapsed) out.push_back({name, member.lapsed_at});
  }
  return out;
}

void BarrierView::lapse(Member& member, std::uint64_t frame) {
  member.state = State::Lapsed;
  member.lapsed_at = frame;
}

BarrierDecision BarrierView::count(std::uint64_t frame) const {
  BarrierDecision decision{frame, 0, 0, false, 0};
  bool any_version = false;
  std::int64_t last_arrival = 0;
  for (const auto& [name, member] : members_) {
    if (member.state == State::Lapsed || member.latest < frame) continue;
    ++decision.members;
    if (const auto arrived = member.arrivals.find(frame); arrived != member.arrivals.end()) {
      decision.version = any_version ? std::min(decision.version, arrived->second.version) : arrived->second.version;
      last_arrival = any_version ? std::max(last_arrival, arrived->second.at_ns) : arrived->second.at_ns;
      any_version = true;
    }
  }
  if (any_version && last_arrival != 0) decision.present_at_ns = last_arrival + present_lead_ns_;
  return decision;
}

}  // namespace aquapool::client::dds
