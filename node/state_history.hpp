#pragma once
// The recent versions of one data pool, as the node's sync modes need them: `free`
// draws the newest, `locked` the newest stamped at or before a time, `barrier` the
// version the server released. Filled by the client's update callback (event
// thread), read by the render thread; the lock guards only a pointer swap, never a
// copy of pool data, so the event thread is never held up by a frame.

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>

#include "render/effect.hpp"

namespace aquapool::node {

struct PoolVersion {
  std::uint64_t version = 0;
  std::int64_t commit_time_ns = 0;  // server clock
  std::int64_t present_at_ns = 0;   // server clock; the writer's stamp
  render::DataElements elements;
};

using PoolVersionPtr = std::shared_ptr<const PoolVersion>;

class StateHistory {
 public:
  explicit StateHistory(std::size_t capacity = 512) : capacity_(capacity) {}

  // Versions must arrive in increasing order; an older or equal one is ignored.
  void push(PoolVersionPtr version);

  PoolVersionPtr newest() const;
  // The newest version whose present_at stamp is ≤ time_ns (null if none is).
  PoolVersionPtr newest_stamped_before(std::int64_t time_ns) const;
  // The newest version ≤ `version` (null if none is held).
  PoolVersionPtr at_version(std::uint64_t version) const;

 private:
  mutable std::mutex mutex_;
  std::deque<PoolVersionPtr> versions_;
  std::size_t capacity_;
};

}  // namespace aquapool::node
