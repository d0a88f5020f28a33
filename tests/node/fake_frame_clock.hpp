#pragma once
// A FrameClock on a synthetic timeline: time stands still until a sleep or the test
// moves it, and the server clock is the local one plus a fixed offset.

#include <algorithm>
#include <cstdint>

#include "node/frame_clock.hpp"

namespace aquapool::node::testing {

class FakeFrameClock : public FrameClock {
 public:
  explicit FakeFrameClock(std::int64_t server_offset_ns = 0, std::int64_t start_ns = 1'000'000'000)
      : now_(start_ns), offset_(server_offset_ns) {}

  std::int64_t local_now_ns() const override { return now_; }
  std::int64_t server_offset_ns() const override { return offset_; }
  void sleep_until_local(std::int64_t local_ns) override { now_ = std::max(now_, local_ns); }

  void advance(std::int64_t ns) { now_ += ns; }
  void advance_to_server(std::int64_t server_ns) { now_ = std::max(now_, server_ns - offset_); }

 private:
  std::int64_t now_;
  std::int64_t offset_;
};

}  // namespace aquapool::node::testing
