#pragma once
// This machine is shared: every figure a bench prints says how busy the host was.

#include <string>

namespace aquapool::bench::harness {

// The 1-minute load average as /proc/loadavg writes it, or "?" where it cannot be read.
std::string load_average();

}  // namespace aquapool::bench::harness
