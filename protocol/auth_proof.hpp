#pragma once
// The handshake proofs of docs/PROTOCOL.md "Session", shared by the server and the
// client library so that both sides compute exactly the same bytes. Pure computation
// (HMAC-SHA256 through OpenSSL's libcrypto), no I/O.
//
//   client proof = HMAC(token, "aquapool-client\0" | server_nonce | client_nonce |
//                              u16 len | client_name | u16 len | role)
//   server proof = HMAC(token, "aquapool-server\0" | client_nonce | server_nonce)
//
// Lengths are little-endian, as everywhere on the wire. An empty token is the empty
// HMAC key (a server without a token, loopback only).

#include <string_view>

#include "protocol/messages.hpp"

namespace aquapool::protocol {

Proof client_proof(std::string_view token, const Nonce& server_nonce, const Nonce& client_nonce,
                   std::string_view client_name, std::string_view role);

Proof server_proof(std::string_view token, const Nonce& client_nonce, const Nonce& server_nonce);

// A nonce for one handshake, from OpenSSL's RAND_bytes (both sides' nonces must never
// repeat); throws std::runtime_error if the generator fails.
Nonce fresh_nonce();

}  // namespace aquapool::protocol
