#include "server/barrier.hpp"

#include <algorithm>

namespace aquapool::server {

std::vector<BarrierReleaseEvent> BarrierBoard::arrive(MemberId member, std::string_view group_name,
                                                      std::uint64_t frame, std::uint64_t version,
                                                      std::uint32_t expected,
                                                      BarrierClock::time_point now) {
  auto it = groups_.find(group_name);
  if (it == groups_.end()) it = groups_.emplace(std::string(group_name), Group{}).first;
  Group& group = it->second;
  if (group.members.insert(member).second && group.lost > 0) --group.lost;

  std::vector<BarrierReleaseEvent> out;
  if (group.last_released && frame <= *group.last_released) {
    // Behind the group (a node that restarted counts from 0 again): released at once
    // as the group's newest frame, so it continues from there and meets the others
    // at the next one.
    out.push_back({it->first, *group.last_released, {member}, group.last_version, expected, false});
    return out;
  }
  auto [pending_it, created] = group.pending.try_emplace(frame);
  Pending& pending = pending_it->second;
  if (created) {
    pending.expected = expected;
    pending.deadline = now + timeout_;
    pending.min_version = version;
  }
  if (std::find(pending.arrived.begin(), pending.arrived.end(), member) == pending.arrived.end()) {
    pending.arrived.push_back(member);
    pending.min_version = std::min(pending.min_version, version);
  }
  release_ready(it->first, group, out);
  return out;
}

std::vector<BarrierReleaseEvent> BarrierBoard::remove_member(MemberId member) {
  std::vector<BarrierReleaseEvent> out;
  for (auto it = groups_.begin(); it != groups_.end();) {
    Group& group = it->second;
    if (group.members.erase(member) == 0) {
      ++it;
      continue;
    }
    ++group.lost;
    for (auto& [frame, pending] : group.pending) std::erase(pending.arrived, member);
    release_ready(it->first, group, out);
    // A group nobody belongs to has nothing left to wait for.
    it = group.members.empty() ? groups_.erase(it) : std::next(it);
  }
  return out;
}

std::vector<BarrierReleaseEvent> BarrierBoard::expire(BarrierClock::time_point now) {
  std::vector<BarrierReleaseEvent> out;
  for (auto& [name, group] : groups_) {
    std::vector<std::uint64_t> overdue;
    for (const auto& [frame, pending] : group.pending) {
      if (pending.deadline <= now) overdue.push_back(frame);
    }
    for (const auto frame : overdue) {
      lapse_absent(group, group.pending.at(frame));
      out.push_back(release(name, group, frame, true));
    }
    // Later frames need not wait for the lapsed members either.
    release_ready(name, group, out);
  }
  return out;
}

std::optional<BarrierClock::time_point> BarrierBoard::next_deadline() const {
  std::optional<BarrierClock::time_point> next;
  for (const auto& [name, group] : groups_) {
    for (const auto& [frame, pending] : group.pending) {
      if (!next || pending.deadline < *next) next = pending.deadline;
    }
  }
  return next;
}

std::size_t BarrierBoard::pending_count() const {
  std::size_t n = 0;
  for (const auto& [name, group] : groups_) n += group.pending.size();
  return n;
}

void BarrierBoard::lapse_absent(Group& group, const Pending& pending) {
  // Whoever did not arrive in time — a hung node, or one of `expected` that never
  // joined — stops being waited for; arriving again re-admits it (see arrive()).
  for (auto it = group.members.begin(); it != group.members.end();) {
    const bool arrived = std::find(pending.arrived.begin(), pending.arrived.end(), *it) != pending.arrived.end();
    it = arrived ? std::next(it) : group.members.erase(it);
  }
  const auto accounted = pending.arrived.size() + group.lost;
  if (pending.expected > accounted) group.lost += static_cast<std::uint32_t>(pending.expected - accounted);
}

void BarrierBoard::release_ready(const std::string& name, Group& group, std::vector<BarrierReleaseEvent>& out) {
  std::vector<std::uint64_t> ready;
  for (const auto& [frame, pending] : group.pending) {
    if (pending.arrived.size() + group.lost >= pending.expected) ready.push_back(frame);
  }
  for (const auto frame : ready) out.push_back(release(name, group, frame, false));
}

BarrierReleaseEvent BarrierBoard::release(const std::string& name, Group& group, std::uint64_t frame,
                                          bool timed_out) {
  auto node = group.pending.extract(frame);
  Pending& pending = node.mapped();
  if (!group.last_released || frame >= *group.last_released) {
    group.last_released = frame;
    group.last_version = pending.min_version;
  }
  return {name, frame, std::move(pending.arrived), pending.min_version, pending.expected, timed_out};
}

}  // namespace aquapool::server
