#pragma once
// What every bench that runs over DDS without a server needs first: whether this
// build has the DDS transport at all, and a domain of its own.

#include <cstdint>
#include <string>

namespace aquapool::bench::harness {

// False, and says so on stderr naming `bench`, where the build has no Cyclone DDS;
// checked before any fork, so no child fails for it.
bool dds_transport_built(const std::string& bench);

// Above the 1..200 the DDS tests take from their pids, so a bench run and a test run
// on this host never share a domain.
std::uint32_t bench_dds_domain();

}  // namespace aquapool::bench::harness
