#pragma once
// What each peer process of `aquapool-bench compare` hands back to the bench, as a
// small text file it writes when it ends: a subscriber's measured deliveries, or a
// display's log of what it showed at each frame.

#include <cstdint>
#include <string>
#include <vector>

namespace aquapool::bench::compare {

struct Delivery {
  std::uint64_t sequence = 0;
  std::int64_t latency_ns = 0;  // receive − send, both on CLOCK_MONOTONIC
};

struct SubscriberResult {
  std::vector<Delivery> measured;  // measured-phase messages, in arrival order
  std::uint64_t ignored = 0;       // payloads that were not bench messages (a pool's initial zeros)
  bool saw_end = false;            // false: the peer ran out of time instead
};

// One frame of a display: the grid slot it belongs to, when the display chose its
// state (≥ slot), and that state's sequence and send time (sequence 0: none yet).
struct ShownFrame {
  std::int64_t slot_ns = 0;
  std::int64_t present_ns = 0;
  std::uint64_t sequence = 0;
  std::int64_t sent_ns = 0;
};

struct DisplayResult {
  std::vector<ShownFrame> frames;  // in present order
  std::uint64_t ignored = 0;
  bool saw_end = false;
};

void write_subscriber_result(const std::string& path, const SubscriberResult& result);
void write_display_result(const std::string& path, const DisplayResult& result);
// Throw std::runtime_error naming the file and the line that is missing or malformed.
SubscriberResult read_subscriber_result(const std::string& path);
DisplayResult read_display_result(const std::string& path);

}  // namespace aquapool::bench::compare
