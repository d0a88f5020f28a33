#include "console/login_gate.hpp"

#include <gtest/gtest.h>

#include "protocol/auth_proof.hpp"

namespace aquapool::console {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;

std::string hex(const std::array<std::uint8_t, 32>& bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (const auto b : bytes) {
    out += kDigits[b >> 4];
    out += kDigits[b & 15];
  }
  return out;
}

protocol::Nonce parse(const std::string& h) {
  protocol::Nonce n{};
  for (std::size_t i = 0; i < n.size(); ++i) n[i] = static_cast<std::uint8_t>(std::stoi(h.substr(2 * i, 2), nullptr, 16));
  return n;
}

// A proof over `nonce` made with `token`, as the login page makes it.
std::string proof(const std::string& token, const std::string& nonce, const protocol::Nonce& client) {
  return hex(protocol::client_proof(token, parse(nonce), client, kLoginName, kLoginRole));
}

TEST(LoginGateTest, WithoutATokenEveryoneIsAdmitted) {
  LoginGate gate("");
  EXPECT_FALSE(gate.required());
  EXPECT_TRUE(gate.admits("", 0));
}

TEST(LoginGateTest, OnlyAFreshProofWithTheTokenOpensASession) {
  protocol::Nonce client{};
  client.fill(3);
  const struct {
    const char* what;
    const char* token;
    std::int64_t answered_at;  // seconds after the challenge
    bool tamper_client_nonce;
    bool logged_in;
  } cases[] = {
      {"good proof", "secret", 1, false, true},
      {"wrong token", "guess", 1, false, false},
      {"after the challenge expired", "secret", 61, false, false},
      {"proof for another client nonce", "secret", 1, true, false},
  };
  for (const auto& c : cases) {
    LoginGate gate("secret");
    const auto nonce = gate.challenge(0);
    EXPECT_EQ(nonce.size(), 64u);
    protocol::Nonce sent = client;
    if (c.tamper_client_nonce) sent[0] ^= 1;
    const auto session = gate.log_in(nonce, hex(sent), proof(c.token, nonce, client), c.answered_at * kSecond);
    EXPECT_EQ(session.has_value(), c.logged_in) << c.what;
    if (session) {
      EXPECT_TRUE(gate.admits("aquapool_console=" + *session, 2 * kSecond)) << c.what;
      EXPECT_FALSE(gate.admits("aquapool_console=" + *session, 13 * 3600 * kSecond)) << c.what << ": after 12 h";
    }
    EXPECT_FALSE(gate.admits("aquapool_console=0123", 2 * kSecond)) << c.what;
  }
}

TEST(LoginGateTest, ANonceWorksOnce) {
  LoginGate gate("secret");
  protocol::Nonce client{};
  const auto nonce = gate.challenge(0);
  EXPECT_TRUE(gate.log_in(nonce, hex(client), proof("secret", nonce, client), kSecond));
  EXPECT_FALSE(gate.log_in(nonce, hex(client), proof("secret", nonce, client), kSecond));
}

TEST(LoginGateTest, OutstandingChallengesAreBounded) {
  LoginGate gate("secret");
  const auto first = gate.challenge(0);
  for (std::size_t i = 0; i < LoginGate::kMaxChallenges; ++i) gate.challenge(0);
  protocol::Nonce client{};
  EXPECT_FALSE(gate.log_in(first, hex(client), proof("secret", first, client), kSecond)) << "the oldest went first";
}

}  // namespace
}  // namespace aquapool::console
