#pragma once
// The recent versions of one pool, as a render node's sync modes pick them: `free`
// draws the newest, `locked` the newest stamped at or before a time, `barrier` the
// version the server released. Filled by the client's update callback (event
// thread), read by the render thread; the lock guards only a deque of pointers, never
// a copy of pool data, so the event thread is never held up by a frame. `Version`
// has `version` and `present_at_ns` (server clock, the writer's stamp) members.

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>

namespace aquapool::pools {

template <typename Version>
class VersionHistory {
 public:
  using Ptr = std::shared_ptr<const Version>;

  explicit VersionHistory(std::size_t capacity = 512) : capacity_(capacity) {}

  // Versions must arrive in increasing order; an older or equal one is ignored, but
  // one older than all that are held means a reconnect to a server that lost its
  // state and numbers versions afresh: the history starts over.
  void push(Ptr version) {
    std::lock_guard lock(mutex_);
    if (!versions_.empty() && version->version <= versions_.back()->version) {
      if (version->version >= versions_.front()->version) return;
      versions_.clear();
    }
    versions_.push_back(std::move(version));
    if (versions_.size() > capacity_) versions_.pop_front();
  }

  Ptr newest() const {
    std::lock_guard lock(mutex_);
    return versions_.empty() ? nullptr : versions_.back();
  }

  // The newest version whose present_at stamp is ≤ time_ns (null if none is).
  Ptr newest_stamped_before(std::int64_t time_ns) const {
    return find_newest([&](const Version& v) { return v.present_at_ns <= time_ns; });
  }

  // The newest version ≤ `version` (null if none is held).
  Ptr at_version(std::uint64_t version) const {
    return find_newest([&](const Version& v) { return v.version <= version; });
  }

 protected:
  // Calls `visit` on the held versions, newest first, under the lock, until it
  // returns false.
  template <typename Visit>
  void newest_first(Visit&& visit) const {
    newest_first_held([&](const Ptr& held) { return visit(*held); });
  }

 private:
  mutable std::mutex mutex_;
  std::deque<Ptr> versions_;
  std::size_t capacity_;

  template <typename Visit>
  void newest_first_held(Visit&& visit) const {
    std::lock_guard lock(mutex_);
    for (auto it = versions_.rbegin(); it != versions_.rend(); ++it) {
      if (!visit(*it)) return;
    }
  }

  template <typename Match>
  Ptr find_newest(Match&& match) const {
    Ptr found;
    newest_first_held([&](const Ptr& held) {
      if (match(*held)) found = held;
      return !found;
    });
    return found;
  }
};

}  // namespace aquapool::pools
