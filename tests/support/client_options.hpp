#pragma once
// The one place a test builds client::ClientOptions: whom to reach and as whom, with
// timeouts that are hang guards for a loaded 2-core machine under ASan rather than
// the library's defaults. A test changes what its scenario needs on the result:
//
//   auto options = test::client_options(server.port(), "writer");
//   options.clock_sync = false;  // pings would muddy the byte counts
//
// Header-only, as it needs the client library, which not every test links.

#include <chrono>
#include <cstdint>
#include <string>

#include "client/client.hpp"
#include "tests/support/dds_domain.hpp"

namespace aquapool::test {

// A client of aquapoold on 127.0.0.1:port in `role`, named `name` (the role when empty).
inline client::ClientOptions client_options(std::uint16_t port, const std::string& role,
                                            const std::string& name = "") {
  client::ClientOptions options;
  options.port = port;
  options.role = role;
  options.client_name = name.empty() ? role : name;
  options.request_timeout = std::chrono::seconds(5);
  options.connect_timeout = std::chrono::seconds(5);
  return options;
}

// A client over DDS in this process's test domain (test_dds_domain()), no server.
inline client::ClientOptions dds_client_options(const std::string& role, const std::string& name = "") {
  auto options = client_options(0, role, name);
  options.transport = "dds";
  options.dds_domain = test_dds_domain();
  return options;
}

}  // namespace aquapool::test
