#include "client/dds/commit_assembler.hpp"

#include <algorithm>
#include <cstring>
#include <iterator>

namespace aquapool::client::dds {

namespace {
// A reader this far behind its writer will not catch up by waiting; start over.
constexpr std::size_t kMaxPendingSamples = 1u << 18;
}  // namespace

CommitAssembler::CommitAssembler(protocol::PoolInfo shape) : shape_(std::move(shape)) {}

bool CommitAssembler::add_element(ElementArrival element) {
  if (element.index >= shape_.element_count || element.bytes.size() != shape_.element_size) return false;
  if (applied_ && element.version <= *applied_) return true;  // a replay of what is applied
  auto& versions = elements_[element.index];
  if (versions.emplace(element.version, std::move(element.bytes)).second) ++pending_samples_;
  return true;
}

bool CommitAssembler::add_marker(MarkerArrival marker) {
  const bool fits = std::all_of(marker.elements.begin(), marker.elements.end(),
                                [&](std::uint32_t index) { return index < shape_.element_count; });
  if (!fits) return false;
  if (applied_ && marker.version <= *applied_) return true;
  const auto version = marker.version;
  if (markers_.emplace(version, std::move(marker)).second) ++pending_samples_;
  return true;
}

// A late joiner holds, per element, the newest few samples: a contiguous tail of that
// element's history. The value at `marker` is the newest sample not after it, which
// is only known when the element holds one (or never had a sample at all).
bool CommitAssembler::can_rebuild(const MarkerArrival& marker) const {
  for (const auto index : marker.elements) {
    const auto found = elements_.find(index);
    if (found == elements_.end() || !found->second.contains(marker.version)) return false;
  }
  return std::all_of(elements_.begin(), elements_.end(), [&](const auto& entry) {
    return entry.second.begin()->first <= marker.version;
  });
}

protocol::Snapshot CommitAssembler::rebuild(const MarkerArrival& marker) {
  protocol::Snapshot snapshot;
  snapshot.pool = shape_;
  snapshot.pool.version = marker.version;
  snapshot.commit_time_ns = marker.commit_time_ns;
  snapshot.present_at_ns = marker.present_at_ns;
  snapshot.data.assign(std::size_t{shape_.element_size} * shape_.element_count, std::byte{0});
  for (const auto& [index, versions] : elements_) {
    auto newest = versions.upper_bound(marker.version);
    if (newest == versions.begin()) continue;
    const auto& bytes = std::prev(newest)->second;
    std::memcpy(snapshot.data.data() + std::size_t{index} * shape_.element_size, bytes.data(), bytes.size());
  }
  return snapshot;
}

void CommitAssembler::forget_up_to(std::uint64_t version) {
  for (auto entry = elements_.begin(); entry != elements_.end();) {
    auto& versions = entry->second;
    const auto end = versions.upper_bound(version);
    pending_samples_ -= static_cast<std::size_t>(std::distance(versions.begin(), end));
    versions.erase(versions.begin(), end);
    entry = versions.empty() ? elements_.erase(entry) : std::next(entry);
  }
  const auto end = markers_.upper_bound(version);
  pending_samples_ -= static_cast<std::size_t>(std::distance(markers_.begin(), end));
  markers_.erase(markers_.begin(), end);
}

AssembledCommits CommitAssembler::drain() {
  AssembledCommits out;
  if (pending_samples_ > kMaxPendingSamples) {
    out.lost = true;
    return out;
  }
  if (!applied_) {
    for (auto marker = markers_.rbegin(); marker != markers_.rend(); ++marker) {
      if (!can_rebuild(marker->second)) continue;
      out.snapshot = rebuild(marker->second);
      applied_ = marker->first;
      forget_up_to(*applied_);
      break;
    }
    if (!applied_) return out;
  }
  // Live: one writer's samples arrive in order, so the next marker must be applied + 1
  // and an element already past that version has lost the value this commit needs.
  while (!markers_.empty()) {
    const auto& marker = markers_.begin()->second;
    if (marker.version != *applied_ + 1) {
      out.lost = true;
      return out;
    }
    std::vector<std::uint32_t> named = marker.elements;
    std::sort(named.begin(), named.end());
    named.erase(std::unique(named.begin(), named.end()), named.end());
    for (const auto index : named) {
      const auto found = elements_.find(index);
      if (found != elements_.end() && found->second.contains(marker.version)) continue;
      if (found != elements_.end() && found->second.rbegin()->first > marker.version) out.lost = true;
      return out;
    }
    protocol::Update update;
    update.pool_id = shape_.pool_id;
    update.version = marker.version;
    update.commit_time_ns = marker.commit_time_ns;
    update.present_at_ns = marker.present_at_ns;
    for (const auto index : named) {
      update.ranges.push_back({index, 1, std::move(elements_[index][marker.version])});
    }
    applied_ = marker.version;
    out.updates.push_back(std::move(update));
    forget_up_to(*applied_);
  }
  return out;
}

}  // namespace aquapool::client::dds
