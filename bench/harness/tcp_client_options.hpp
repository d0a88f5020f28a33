#pragma once
// The options of a bench's own client of an aquapoold (or of a relay in front of
// one) on loopback: its port, a name for the server's logs, a role, a timeout.

#include <chrono>
#include <cstdint>
#include <string>

#include "client/client.hpp"

namespace aquapool::bench::harness {

inline client::ClientOptions tcp_client_options(std::uint16_t port, std::string name, std::string role,
                                                std::chrono::milliseconds request_timeout) {
  client::ClientOptions o;
  o.port = port;
  o.client_name = std::move(name);
  o.role = std::move(role);
  o.request_timeout = request_timeout;
  return o;
}

}  // namespace aquapool::bench::harness
