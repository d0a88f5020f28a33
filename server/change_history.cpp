#include "server/change_history.hpp"

namespace aquapool::server {

void ChangeHistory::record(std::uint64_t version, std::span<const protocol::ElementRange> ranges) {
  Commit commit{version, {}};
  if (ranges.size() > kMaxRanges / 4) {
    // A commit this scattered would crowd out the rest; "everything changed" is
    // a true superset and costs one range.
    commit.ranges.push_back({0, element_count_, {}});
  } else {
    commit.ranges.reserve(ranges.size());
    for (const auto& r : ranges) commit.ranges.push_back({r.first, r.count, {}});
  }
  ranges_ += commit.ranges.size();
  commits_.push_back(std::move(commit));
  while (commits_.size() > kMaxCommits || ranges_ > kMaxRanges) {
    ranges_ -= commits_.front().ranges.size();
    commits_.pop_front();
  }
}

bool ChangeHistory::changes_since(std::uint64_t held_version, std::uint64_t current_version,
                                  pools::DirtySet& dirty) const {
  if (held_version > current_version) return false;
  if (held_version == current_version) return true;
  if (commits_.empty() || commits_.front().version > held_version + 1 || commits_.back().version != current_version) {
    return false;
  }
  for (auto it = commits_.begin() + static_cast<std::ptrdiff_t>(held_version + 1 - commits_.front().version);
       it != commits_.end(); ++it) {
    dirty.mark(it->ranges);
  }
  return true;
}

}  // namespace aquapool::server
