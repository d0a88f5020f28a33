#include "client/server_address.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

namespace aquapool::client {

using protocol::ErrorCode;
using protocol::ProtocolError;

std::string read_token_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ProtocolError(ErrorCode::InvalidArgument, "cannot read token file '" + path + "'");
  std::stringstream text;
  text << file.rdbuf();
  auto token = text.str();
  while (!token.empty() && (token.back() == '\n' || token.back() == '\r')) token.pop_back();
  if (token.empty()) throw ProtocolError(ErrorCode::InvalidArgument, "token file '" + path + "' is empty");
  return token;
}

ClientOptions options_for_server(const std::string& server, const std::string& token_file) {
  ClientOptions options;
  const auto colon = server.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    throw ProtocolError(ErrorCode::InvalidArgument, "--server wants HOST:PORT, got '" + server + "'");
  }
  std::string host = server.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  const std::string port_text = server.substr(colon + 1);
  unsigned port = 0;
  const auto [end, error] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (error != std::errc{} || end != port_text.data() + port_text.size() || port == 0 || port > 65535) {
    throw ProtocolError(ErrorCode::InvalidArgument, "--server port '" + port_text + "' is not in 1..65535");
  }
  options.host = host;
  options.port = static_cast<std::uint16_t>(port);
  if (!token_file.empty()) options.token = read_token_file(token_file);
  return options;
}

}  // namespace aquapool::client
