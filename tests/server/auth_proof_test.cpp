#include "protocol/auth_proof.hpp"

#include <gtest/gtest.h>

#include "server/authenticator.hpp"

namespace aquapool {
namespace {

std::string hex(const protocol::Proof& proof) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (const auto byte : proof) {
    out += digits[byte >> 4];
    out += digits[byte & 0xf];
  }
  return out;
}

protocol::Nonce filled(std::uint8_t value) {
  protocol::Nonce nonce;
  nonce.fill(value);
  return nonce;
}

// Known answers computed once, independently of this code, with OpenSSL's CLI:
//   python3 -c "open('c.bin','wb').write(b'aquapool-client\x00' + b'\x11'*32 + b'\x22'*32
//                + (6).to_bytes(2,'little') + b'node-1' + (4).to_bytes(2,'little') + b'node')"
//   openssl dgst -sha256 -hmac s3cret c.bin
//   python3 -c "open('s.bin','wb').write(b'aquapool-server\x00' + b'\x22'*32 + b'\x11'*32)"
//   openssl dgst -sha256 -hmac s3cret s.bin
TEST(AuthProofTest, ClientProofMatchesOpenSslCli) {
  const auto proof = protocol::client_proof("s3cret", filled(0x11), filled(0x22), "node-1", "node");
  EXPECT_EQ(hex(proof), "2e102a925d1f57c4c45a409ddac4312dad503e4f702fbab766aba4cc0e0fb0ab");
}

TEST(AuthProofTest, ServerProofMatchesOpenSslCli) {
  const auto proof = protocol::server_proof("s3cret", filled(0x22), filled(0x11));
  EXPECT_EQ(hex(proof), "a031902d9ff73fb8e80beed3e99c497c8068cce22570c24b636ebd3e4e8d4b4e");
}

TEST(AuthProofTest, EveryInputChangesTheProof) {
  const auto base = protocol::client_proof("s3cret", filled(1), filled(2), "n", "node");
  EXPECT_NE(base, protocol::client_proof("s3creT", filled(1), filled(2), "n", "node"));
  EXPECT_NE(base, protocol::client_proof("s3cret", filled(3), filled(2), "n", "node"));
  EXPECT_NE(base, protocol::client_proof("s3cret", filled(1), filled(3), "n", "node"));
  EXPECT_NE(base, protocol::client_proof("s3cret", filled(1), filled(2), "m", "node"));
  EXPECT_NE(base, protocol::client_proof("s3cret", filled(1), filled(2), "n", "admin"));
  // Lengths are part of the message: moving a character from name to role differs.
  EXPECT_NE(protocol::client_proof("k", filled(1), filled(2), "ab", "c"),
            protocol::client_proof("k", filled(1), filled(2), "a", "bc"));
}

TEST(AuthenticatorTest, VerifiesOnlyProofsMadeWithItsTokenForItsNonce) {
  const server::Authenticator authenticator("s3cret");
  const auto server_nonce = protocol::fresh_nonce();
  protocol::Handshake handshake{"node-1", "node", filled(7), {}};
  handshake.proof = protocol::client_proof("s3cret", server_nonce, handshake.client_nonce, "node-1", "node");
  EXPECT_TRUE(authenticator.verify(handshake, server_nonce));
  EXPECT_FALSE(authenticator.verify(handshake, protocol::fresh_nonce()));  // a replay elsewhere
  handshake.proof = protocol::client_proof("guess", server_nonce, handshake.client_nonce, "node-1", "node");
  EXPECT_FALSE(authenticator.verify(handshake, server_nonce));
}

TEST(AuthenticatorTest, WithoutATokenTheEmptyKeyIsUsed) {
  const server::Authenticator authenticator("");
  EXPECT_FALSE(authenticator.has_token());
  const auto nonce = filled(9);
  protocol::Handshake handshake{"c", "node", filled(4), {}};
  handshake.proof = protocol::client_proof("", nonce, handshake.client_nonce, "c", "node");
  EXPECT_TRUE(authenticator.verify(handshake, nonce));
}

TEST(AuthenticatorTest, NoncesAreFresh) {
  EXPECT_NE(protocol::fresh_nonce(), protocol::fresh_nonce());
}

}  // namespace
}  // namespace aquapool
