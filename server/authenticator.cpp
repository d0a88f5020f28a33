#include "server/authenticator.hpp"

#include <openssl/crypto.h>

#include "protocol/auth_proof.hpp"

namespace aquapool::server {

bool Authenticator::verify(const protocol::Handshake& handshake, const protocol::Nonce& server_nonce) const {
  const protocol::Proof expected =
      protocol::client_proof(token_, server_nonce, handshake.client_nonce, handshake.client_name, handshake.role);
  return CRYPTO_memcmp(expected.data(), handshake.proof.data(), expected.size()) == 0;
}

protocol::Proof Authenticator::welcome_proof(const protocol::Nonce& client_nonce,
                                             const protocol::Nonce& server_nonce) const {
  return protocol::server_proof(token_, client_nonce, server_nonce);
}

}  // namespace aquapool::server
