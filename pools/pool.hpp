#pragma once
// The pool model shared by the server and the client replica: a named array of
// fixed-size elements with a version per element and per pool. A write batch is
// validated whole before anything changes, so a commit is all or nothing and a
// reader never sees half of one.
//
// Not thread-safe: the server touches pools from its one I/O thread, and the client
// replica publishes copies to the render thread (client/replica.hpp).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "protocol/messages.hpp"

namespace aquapool::pools {

using protocol::ElementRange;
using protocol::Error;
using protocol::PoolInfo;

struct PoolShapeLimits {
  std::uint64_t max_pool_bytes = 768u * 1024u;  // a snapshot must fit one message
  std::uint32_t max_element_count = 1u << 20;
};

// Checks a requested kind / element size / count; element_size 0 means the kind's
// default. Returns the effective element size, or an error naming the bad value.
std::uint32_t resolve_element_size(protocol::PoolKind kind, std::uint32_t element_size, std::uint32_t count,
                                   const PoolShapeLimits& limits, std::optional<Error>& error);

class Pool {
 public:
  explicit Pool(PoolInfo info);  // info.element_size must already be resolved
  // A pool as a snapshot recorded it, version and all. Throws ProtocolError
  // (malformed_payload) when the data or the element versions do not fit the shape.
  Pool(PoolInfo info, std::int64_t commit_time_ns, std::int64_t present_at_ns, protocol::Bytes data,
       std::vector<std::uint64_t> element_versions);

  const PoolInfo& info() const { return info_; }
  std::uint64_t version() const { return info_.version; }
  std::int64_t commit_time_ns() const { return commit_time_ns_; }
  std::int64_t present_at_ns() const { return present_at_ns_; }
  std::uint32_t element_count() const { return info_.element_count; }
  std::uint32_t element_size() const { return info_.element_size; }

  std::span<const std::byte> data() const { return data_; }
  std::span<const std::byte> element(std::uint32_t index) const;
  std::uint64_t element_version(std::uint32_t index) const;  // throws IndexOutOfRange
  std::span<const std::uint64_t> element_versions() const { return element_versions_; }

  // Every range inside the pool and of the right byte length; nullopt when good.
  std::optional<Error> validate(std::span<const ElementRange> ranges) const;

  // Applies validated ranges as one commit: the pool's next version, one time stamp.
  // Returns the new version. Throws ProtocolError if validation fails.
  std::uint64_t commit(std::span<const ElementRange> ranges, std::int64_t commit_time_ns, std::int64_t present_at_ns);

  // Replica side: take a server's update or snapshot, version and all. Updates with a
  // version not newer than the pool's are ignored (returns false).
  bool apply_update(const protocol::Update& update);
  void apply_snapshot(const protocol::Snapshot& snapshot);
  // Replica side: makes this pool equal to `newer`, a later state of the same history
  // (no snapshot between the two), copying only the elements whose version is newer
  // than this pool's. Throws std::logic_error when the shapes differ or `newer` is
  // older: the caller copies the whole pool then.
  void catch_up_to(const Pool& newer);

  protocol::Snapshot snapshot() const;

 private:
  PoolInfo info_;
  std::int64_t commit_time_ns_ = 0;
  std::int64_t present_at_ns_ = 0;
  std::vector<std::byte> data_;
  std::vector<std::uint64_t> element_versions_;

  void write_ranges(std::span<const ElementRange> ranges, std::uint64_t version);
};

// The elements a subscriber has not been sent yet. Coalescing is built in: marking
// an element twice costs nothing, and the update built from the set carries each
// element's value as of the pool's current version, so memory per subscriber is
// bounded by the pool's size however slow the subscriber is.
class DirtySet {
 public:
  explicit DirtySet(std::uint32_t element_count) : bits_((element_count + 63) / 64, 0) {}

  void mark(std::span<const ElementRange> ranges);
  void mark_all(std::uint32_t element_count);
  bool empty() const { return commits_ == 0; }
  std::uint32_t commits() const { return commits_; }

  // The pending elements as an update with their current values; clears the set.
  protocol::Update take_update(const Pool& pool);

 private:
  std::vector<std::uint64_t> bits_;
  std::uint32_t commits_ = 0;
};

// Builds the update that carries exactly `ranges` of `pool` at its current version.
protocol::Update make_update(const Pool& pool, std::span<const ElementRange> ranges, std::uint32_t commits);

}  // namespace aquapool::pools
