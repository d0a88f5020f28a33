#include "protocol/auth_proof.hpp"

#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <openssl/rand.h>

#include <stdexcept>

#include "protocol/byte_io.hpp"

namespace aquapool::protocol {
namespace {

Proof hmac_sha256(std::string_view key, const std::vector<std::byte>& message) {
  // OpenSSL wants a non-null key pointer even for a zero-length key.
  static const unsigned char kEmptyKey = 0;
  const void* key_data = key.empty() ? static_cast<const void*>(&kEmptyKey) : key.data();
  Proof proof{};
  unsigned int length = 0;
  const unsigned char* ok =
      HMAC(EVP_sha256(), key_data, static_cast<int>(key.size()), reinterpret_cast<const unsigned char*>(message.data()),
           message.size(), proof.data(), &length);
  if (ok == nullptr || length != proof.size()) throw std::runtime_error("HMAC-SHA256 failed in OpenSSL");
  return proof;
}

void label(ByteWriter& w, std::string_view text) {
  // The terminating NUL is part of the label, so no label is a prefix of another.
  w.raw(std::as_bytes(std::span(text.data(), text.size())));
  w.integer(std::uint8_t{0});
}

}  // namespace

Proof client_proof(std::string_view token, const Nonce& server_nonce, const Nonce& client_nonce,
                   std::string_view client_name, std::string_view role) {
  std::vector<std::byte> message;
  ByteWriter w(message);
  label(w, "aquapool-client");
  w.fixed(server_nonce);
  w.fixed(client_nonce);
  w.string(client_name);
  w.string(role);
  return hmac_sha256(token, message);
}

Proof server_proof(std::string_view token, const Nonce& client_nonce, const Nonce& server_nonce) {
  std::vector<std::byte> message;
  ByteWriter w(message);
  label(w, "aquapool-server");
  w.fixed(client_nonce);
  w.fixed(server_nonce);
  return hmac_sha256(token, message);
}

Nonce fresh_nonce() {
  Nonce nonce{};
  if (RAND_bytes(nonce.data(), static_cast<int>(nonce.size())) != 1) {
    throw std::runtime_error("RAND_bytes could not produce a nonce");
  }
  return nonce;
}

}  // namespace aquapool::protocol
