#include "server/authenticator.hpp"

#include <openssl/crypto.h>
#include <openssl/rand.h>

#include <stdexcept>

#include "protocol/auth_proof.hpp"

namespace aquapool::server {

protocol::Nonce Authenticator::fresh_nonce() {
  protocol::Nonce nonce{};
  if (RAND_bytes(nonce.data(), static_cast<int>(nonce.size())) != 1) {
    throw std::runtime_error("RAND_bytes could not produce a nonce");
  }
  return nonce;
}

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
