#pragma once
// The DDS domain of this test process, so that parallel test runs never see each
// other's pools: over DDS a domain is a network, not a process.

#include <cstdint>

#include <unistd.h>

namespace aquapool::test {

inline std::uint32_t test_dds_domain() { return 1 + static_cast<std::uint32_t>(::getpid()) % 200; }

}  // namespace aquapool::test
