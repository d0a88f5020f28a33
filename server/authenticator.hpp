#pragma once
// The server side of the challenge–response handshake (docs/PROTOCOL.md "Session").
// Holds the shared token and checks proofs in constant time; the nonces come from
// protocol::fresh_nonce().

#include <string>

#include "protocol/messages.hpp"

namespace aquapool::server {

class Authenticator {
 public:
  explicit Authenticator(std::string token) : token_(std::move(token)) {}

  bool has_token() const { return !token_.empty(); }

  // Whether the handshake's proof was made with our token for this server nonce.
  bool verify(const protocol::Handshake& handshake, const protocol::Nonce& server_nonce) const;

  protocol::Proof welcome_proof(const protocol::Nonce& client_nonce, const protocol::Nonce& server_nonce) const;

 private:
  std::string token_;
};

}  // namespace aquapool::server
