#pragma once
// Which clock a process's steady clock is. steady_clock is the kernel's
// CLOCK_MONOTONIC, so every process on one kernel (in one time namespace) reads the
// same clock: two such processes need no estimate of the offset between them, it is
// exactly 0. A clock estimated from pings is off by up to half a round trip, and on a
// busy host that round trip grows; nodes that present "at the same server time" then
// present microseconds to milliseconds apart, and a display-wall camera sees it.
//
// The domain is the kernel's boot id mixed with the time namespace; a process that
// cannot read either has the unknown domain, which matches none.

#include <array>
#include <cstdint>

namespace aquapool::protocol {

using ClockDomain = std::array<std::uint8_t, 16>;

// This process's domain (read once).
const ClockDomain& this_clock_domain();

// Whether two processes' steady clocks are one clock; false when either is unknown.
bool same_clock(const ClockDomain& a, const ClockDomain& b);

// The domain from a boot id ("1b4e28ba-2fa1-11d2-883f-0016d3cca427") and the time
// namespace's inode (0: none). Unknown for a malformed boot id.
ClockDomain clock_domain_from(const char* boot_id, std::uint64_t time_namespace);

}  // namespace aquapool::protocol
