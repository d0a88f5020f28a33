#include "client/dds/commit_assembler.hpp"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <span>

namespace aquapool::client::dds {

namespace {
// A reader this far behind its writer will not catch up by waiting; start over.
constexpr std::size_t kMaxPendingSamples = 1u << 18;
}  // namespace

CommitAssembler::CommitAssembler(protocol::PoolInfo shape) : shape_(std::move(shape)) {}

bool CommitAssembler::add_element(ElementArrival element) {
  if (element.index >= shape_.element_count || element.bytes.size() != shape_.element_size) return false;
  if (applied_) return true;  // live commits come whole in their markers
  auto& versions = elements_[element.index];
  if (versions.insert_or_assign(element.version, std::move(element.bytes)).second) ++pending_samples_;
  return true;
}

bool CommitAssembler::add_marker(MarkerArrival marker) {
  const bool fits = std::all_of(marker.elements.begin(), marker.elements.end(),
                                [&](std::uint32_t index) { return index < shape_.element_count; });
  if (!fits || marker.values.size() != marker.elements.size() * std::size_t{shape_.element_size}) return false;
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
  // Live: one writer's markers arrive in order, so the next must be applied + 1. The
  // markers taken together become one update of their newest values, as aquapoold
  // coalesces the commits a subscriber has not yet been sent: a subscriber that fell
  // behind catches up in one step instead of working through a backlog.
  std::map<std::uint32_t, std::span<const std::byte>> newest;  // index → bytes in markers_
  const MarkerArrival* last = nullptr;
  std::uint32_t commits = 0;
  for (const auto& [version, marker] : markers_) {
    if (version != *applied_ + commits + 1) {
      out.lost = true;
      return out;
    }
    const auto size = std::size_t{shape_.element_size};
    for (std::size_t i = 0; i < marker.elements.size(); ++i) {
      newest[marker.elements[i]] = std::span(marker.values).subspan(i * size, size);
    }
    last = &marker;
    ++commits;
  }
  if (last == nullptr) return out;
  protocol::Update update;
  update.pool_id = shape_.pool_id;
  update.version = last->version;
  update.commits = commits;
  update.commit_time_ns = last->commit_time_ns;
  update.present_at_ns = last->present_at_ns;
  // A run of consecutive elements is one range.
  for (const auto& [index, bytes] : newest) {
    auto* run = update.ranges.empty() ? nullptr : &update.ranges.back();
    if (run == nullptr || run->first + run->count != index) {
      update.ranges.push_back({index, 0, {}});
      run = &update.ranges.back();
    }
    run->count += 1;
    run->bytes.insert(run->bytes.end(), bytes.begin(), bytes.end());
  }
  applied_ = update.version;
  out.update = std::move(update);
  forget_up_to(*applied_);
  return out;
}

}  // namespace aquapool::client::dds
