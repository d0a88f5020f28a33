#include "client/dds/silence_watch.hpp"

#include <algorithm>

namespace aquapool::client::dds {

void SilenceWatch::heard(const std::string& member, Clock::time_point at) {
  auto [it, first] = members_.try_emplace(member);
  Member& m = it->second;
  if (first) {
    m.first = m.last = m.window_start = at;
    return;
  }
  if (at < m.last) return;  // taken out of order: no gap to learn from
  if (at - m.window_start >= kWindow) {
    // A window that ended long ago says nothing about now.
    m.previous_longest_gap = at - m.window_start < 2 * kWindow ? m.longest_gap : Clock::duration{};
    m.longest_gap = {};
    m.window_start = at;
  }
  m.longest_gap = std::max(m.longest_gap, at - m.last);
  m.last = at;
}

SilenceWatch::Clock::duration SilenceWatch::allowance(const Member& m) {
  const Clock::duration least = m.last - m.first < kWindow ? Clock::duration{kUnlearned} : Clock::duration{kQuickest};
  return std::max(least, kSlack * std::max(m.longest_gap, m.previous_longest_gap));
}

SilenceWatch::Clock::duration SilenceWatch::allowance(const std::string& member) const {
  const auto it = members_.find(member);
  return it == members_.end() ? Clock::duration{kQuickest} : allowance(it->second);
}

std::vector<SilenceWatch::Silent> SilenceWatch::silent(Clock::time_point now) const {
  std::vector<Silent> out;
  for (const auto& [member, m] : members_) {
    if (now - m.last > allowance(m)) out.push_back({member, now - m.last});
  }
  return out;
}

}  // namespace aquapool::client::dds
