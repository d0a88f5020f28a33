#pragma once
// A blocking HTTP/1.1 request to 127.0.0.1 (Boost.Beast): what the console's bench
// and tests ask aquapool-console and Chromium's DevTools. One request per connection,
// 10 s at most.

#include <string>

namespace aquapool::bench::harness {

struct HttpReply {
  unsigned status = 0;
  std::string content_type{};
  std::string set_cookie{};
  std::string body{};
};

// Throws boost::system::system_error when the console cannot be reached.
HttpReply http_request(unsigned short port, const std::string& method, const std::string& target,
                       const std::string& body = "", const std::string& cookie = "");

}  // namespace aquapool::bench::harness
