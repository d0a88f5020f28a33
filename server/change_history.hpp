#pragma once
// Which elements each recent commit of one pool changed — indices only, since a
// resuming subscriber is sent the pool's current values — so that a client that
// reconnects holding version v gets just what changed after v (protocol::Resumed).
// Bounded: at most kMaxCommits commits and kMaxRanges ranges in all; the oldest are
// forgotten first, and a client older than that gets a full snapshot instead.
// Not thread-safe: the server's one I/O thread owns it.

#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "pools/pool.hpp"

namespace aquapool::server {

class ChangeHistory {
 public:
  // About a minute of a 60 Hz writer, and 512 KiB of indices at most.
  static constexpr std::size_t kMaxCommits = 4096;
  static constexpr std::size_t kMaxRanges = 65536;

  explicit ChangeHistory(std::uint32_t element_count) : element_count_(element_count) {}

  // Records commit `version` (each commit's version is the previous one's plus one).
  void record(std::uint64_t version, std::span<const protocol::ElementRange> ranges);

  // Marks in `dirty` every element that commits after `held_version` up to
  // `current_version` changed, one commit each; false (and `dirty` untouched) when
  // the history no longer reaches back that far.
  bool changes_since(std::uint64_t held_version, std::uint64_t current_version, pools::DirtySet& dirty) const;

  std::size_t commits() const { return commits_.size(); }

 private:
  struct Commit {
    std::uint64_t version = 0;
    std::vector<protocol::ElementRange> ranges;  // first and count only, no bytes
  };
  std::uint32_t element_count_;
  std::deque<Commit> commits_;
  std::size_t ranges_ = 0;
};

}  // namespace aquapool::server
