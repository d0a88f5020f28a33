#pragma once
// The client's half of the handshake (docs/PROTOCOL.md, "Session"): answer the
// server's Challenge with the proof that this client holds the token, then check that
// the Welcome proves the server holds the same one. Pure computation: the owner
// (client/tcp_transport.cpp) sends what answer() returns and passes the next message
// to check(). Either step can end the attempt with the error that says why.

#include <optional>
#include <string>
#include <variant>

#include "protocol/error.hpp"
#include "protocol/messages.hpp"

namespace aquapool::client::tcp {

class ClientHandshake {
 public:
  // `client_nonce` must not repeat across connections (it need not be secret);
  // `peer` names the server in messages: "127.0.0.1:7400".
  ClientHandshake(std::string client_name, std::string role, std::string token, protocol::Nonce client_nonce,
                  std::string peer);

  // The Handshake answering the server's first message, or why the attempt ends: the
  // server refused the connection (its Error), or it sent something else.
  std::variant<protocol::Handshake, protocol::Error> answer(const protocol::Message& challenge);
  // nullopt when `welcome` proves the server holds the token; otherwise why not.
  std::optional<protocol::Error> check(const protocol::Message& welcome) const;

 private:
  std::string client_name_;
  std::string role_;
  std::string token_;
  protocol::Nonce client_nonce_;
  protocol::Nonce server_nonce_{};
  std::string peer_;
};

}  // namespace aquapool::client::tcp
