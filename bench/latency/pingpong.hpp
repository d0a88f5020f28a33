#pragma once
// The floor for fan-out latency: a raw loopback TCP ping-pong between two threads
// with blocking sockets and TCP_NODELAY, no framing, no library. Whatever aquapool
// adds on top of the kernel's loopback path shows against this.

#include <cstddef>
#include <vector>

namespace aquapool::bench::latency {

// Round-trip times in microseconds for `rounds` exchanges of `message_size` bytes,
// back to back (rate_hz 0) or one every 1/rate_hz seconds.
std::vector<double> raw_tcp_pingpong(std::size_t rounds, std::size_t message_size, double rate_hz);

}  // namespace aquapool::bench::latency
