#pragma once
// The network conditions a relay imposes on every byte it forwards. TCP delivers a
// byte stream in order and retransmits what the network loses, so each condition is
// expressed as what it does to that stream (docs/FAULTS.md):
//  - delay/jitter: every chunk read is held for delay ± jitter (uniform), but never
//    overtakes the chunk before it (TCP does not reorder what it delivers);
//  - drop: each attempt to pass on the bytes that are due is lost with this
//    probability, and a lost attempt costs what TCP pays for it: a retransmission
//    timeout (doubling for each repeated loss) during which those bytes and
//    everything behind them wait. Loss on TCP is a stall, never a gap;
//  - blackhole: nothing moves in either direction; held and unread bytes wait, as
//    they do in kernel buffers during an outage, and flow again when it ends;
//  - throttle: at most this many bytes per second per direction of a connection.
// Cutting connections is an event, not a condition (Relay::cut).

#include <chrono>
#include <cstdint>

namespace aquapool::relay {

struct FaultState {
  std::chrono::milliseconds delay{0};
  std::chrono::milliseconds jitter{0};
  double drop_probability = 0.0;                  // per chunk, [0, 1)
  std::chrono::milliseconds retransmit_timeout{200};  // Linux's minimum RTO
  bool blackhole = false;
  std::uint64_t bandwidth_bytes_per_s = 0;  // 0: unlimited

  bool operator==(const FaultState&) const = default;
};

}  // namespace aquapool::relay
