#pragma once
// A lock-free triple buffer: one writer thread fills the back slot and publishes it
// with one atomic exchange; one reader thread takes the newest published slot with
// another. Neither ever waits for the other, and the reader never sees a slot while
// it is being written.
//
// Contract: exactly one writer thread and at most one reader thread at a time. The
// reference returned by acquire() stays valid (and unchanged) until the reader's
// next acquire().

#include <array>
#include <atomic>
#include <cstdint>

namespace aquapool::client {

template <typename T>
class TripleBuffer {
 public:
  explicit TripleBuffer(const T& initial) : slots_{initial, initial, initial} {}

  // Writer side: the slot to fill. It holds an older value than the last one
  // published, so the writer overwrites it completely.
  T& back() { return slots_[back_]; }

  void publish() {
    back_ = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel) & kIndex;
  }

  // Reader side: the newest published value (or the one returned last time if
  // nothing new was published since).
  const T& acquire() {
    if (middle_.load(std::memory_order_relaxed) & kFresh) {
      front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    }
    return slots_[front_];
  }

 private:
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;  // the middle slot holds a value the reader has not taken

  std::array<T, 3> slots_;
  std::uint8_t back_ = 0;                 // writer-owned
  std::atomic<std::uint8_t> middle_{1};   // shared
  std::uint8_t front_ = 2;                // reader-owned
};

}  // namespace aquapool::client
