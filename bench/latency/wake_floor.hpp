#pragma once
// What waking a sleeping thread costs on this host, on the waker's CPU and on another
// one. Every fan-out hop is such a wake-up (the server's send wakes the subscriber,
// the ack wakes the writer), and where the kernel puts the woken thread decides
// whether hops overlap: when a wake-up on an idle CPU costs far more than one on the
// waker's, the kernel keeps woken threads on the waker's CPU, and the server, the
// writer and the subscribers take turns on one CPU instead of running side by side.

#include <cstddef>
#include <optional>
#include <vector>

namespace aquapool::bench::latency {

enum class WakeCpu { Same, Other };

// Microseconds from an eventfd write to the woken thread running, `rounds` times at
// `rate_hz`; the waker stays busy for a moment after each write, as the server does
// while it sends on. Both threads are pinned; nothing when this process may not run
// on two CPUs (`Other`) or may not pin its threads.
std::optional<std::vector<double>> wake_latency_us(WakeCpu where, std::size_t rounds, double rate_hz);

}  // namespace aquapool::bench::latency
