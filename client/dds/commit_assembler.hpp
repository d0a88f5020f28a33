#pragma once
// Turns the samples a DDS reader takes for one pool (element values and commit
// markers, in any interleaving) into whole commits, so a replica never holds half of
// one (docs/DDS.md, "Commit markers"). Pure logic, no DDS: the transport feeds it
// what it took and hands on what drain() returns.
//
// Before the first snapshot it waits for the newest marker whose commit it can
// rebuild from the element samples it holds; after that it applies markers strictly
// in version order, from the bytes they carry, all that a drain finds as one update,
// and needs no element samples (the transport then closes its element reader). A gap
// (a marker or element sample that can no longer arrive, e.g. a reader history that
// overflowed) sets `lost`: the caller must start over with fresh readers.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "protocol/messages.hpp"

namespace aquapool::client::dds {

struct ElementArrival {
  std::uint32_t index = 0;
  std::uint64_t version = 0;
  protocol::Bytes bytes;
};

struct MarkerArrival {
  std::uint64_t version = 0;
  std::int64_t commit_time_ns = 0;
  std::int64_t present_at_ns = 0;
  std::vector<std::uint32_t> elements;  // the elements commit `version` changed
  protocol::Bytes values;               // their bytes, element_size each, in that order
};

struct AssembledCommits {
  std::optional<protocol::Snapshot> snapshot;  // the first whole state
  // Then the later commits taken since, as one update of their newest values
  // (update.commits says how many), as aquapoold coalesces for a busy subscriber.
  std::optional<protocol::Update> update;
  bool lost = false;
};

class CommitAssembler {
 public:
  // shape.version is ignored; shape.element_size and element_count bound what is
  // accepted.
  explicit CommitAssembler(protocol::PoolInfo shape);

  // Return false (and keep nothing) for a sample that does not fit the pool's shape.
  // Of two element samples of one version, the later wins, as in the writer's batch.
  bool add_element(ElementArrival element);
  bool add_marker(MarkerArrival marker);

  AssembledCommits drain();

  bool has_snapshot() const { return applied_.has_value(); }

 private:
  protocol::PoolInfo shape_;
  std::optional<std::uint64_t> applied_;
  std::map<std::uint32_t, std::map<std::uint64_t, protocol::Bytes>> elements_;  // index → version → bytes
  std::map<std::uint64_t, MarkerArrival> markers_;
  std::size_t pending_samples_ = 0;

  bool can_rebuild(const MarkerArrival& marker) const;
  protocol::Snapshot rebuild(const MarkerArrival& marker);
  void forget_up_to(std::uint64_t version);
};

}  // namespace aquapool::client::dds
