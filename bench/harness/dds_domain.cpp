#include "bench/harness/dds_domain.hpp"

#include <iostream>
#include <stdexcept>

#include <unistd.h>

#include "client/transport.hpp"

namespace aquapool::bench::harness {

bool dds_transport_built(const std::string& bench) {
  try {
    client::make_transport("dds", client::TransportOptions{});
    return true;
  } catch (const std::invalid_argument& error) {
    std::cerr << bench << ": " << error.what() << "\n";
    return false;
  }
}

std::uint32_t bench_dds_domain() { return 201 + static_cast<std::uint32_t>(getpid()) % 29; }

}  // namespace aquapool::bench::harness
