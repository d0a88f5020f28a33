// The client's half of the handshake, without a socket: the proof it answers a
// Challenge with, and each way the server's side can end the attempt.

#include "client/tcp/client_handshake.hpp"

#include <gtest/gtest.h>

#include "protocol/auth_proof.hpp"

namespace aquapool::client::tcp {
namespace {

using protocol::ErrorCode;
using protocol::Message;

const protocol::Nonce kClientNonce{1, 2, 3};
const protocol::Nonce kServerNonce{9, 8, 7};

ClientHandshake handshake() { return {"node-0", "node", "secret", kClientNonce, "127.0.0.1:7400"}; }

TEST(ClientHandshakeTest, AChallengeIsAnsweredWithTheProofOfTheToken) {
  auto steps = handshake();
  const auto answer = steps.answer(protocol::Challenge{kServerNonce, "aquapoold"});
  const auto& sent = std::get<protocol::Handshake>(answer);
  EXPECT_EQ(sent.client_name, "node-0");
  EXPECT_EQ(sent.role, "node");
  EXPECT_EQ(sent.client_nonce, kClientNonce);
  EXPECT_EQ(sent.proof, protocol::client_proof("secret", kServerNonce, kClientNonce, "node-0", "node"));

  EXPECT_FALSE(steps.check(protocol::Welcome{1, protocol::server_proof("secret", kClientNonce, kServerNonce)}));
}

TEST(ClientHandshakeTest, AServerThatCannotProveTheTokenFailsAuthentication) {
  auto steps = handshake();
  steps.answer(protocol::Challenge{kServerNonce, "aquapoold"});
  const auto refused = steps.check(protocol::Welcome{1, protocol::server_proof("other", kClientNonce, kServerNonce)});
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->code, ErrorCode::AuthFailed);
  EXPECT_EQ(refused->message, "the server at 127.0.0.1:7400 could not prove it holds the same token");
}

TEST(ClientHandshakeTest, EachWrongFirstMessageEndsTheAttemptWithItsCode) {
  const struct {
    Message received;
    ErrorCode code;
    const char* message;
  } cases[] = {
      {protocol::ErrorMessage{ErrorCode::LimitExceeded, "256 connections (--max-connections)"},
       ErrorCode::LimitExceeded, "the server refused the connection: 256 connections (--max-connections)"},
      {protocol::Welcome{}, ErrorCode::UnexpectedMessage, "expected Challenge, got Welcome"},
  };
  for (const auto& c : cases) {
    auto steps = handshake();
    const auto answer = steps.answer(c.received);
    const auto* error = std::get_if<protocol::Error>(&answer);
    ASSERT_NE(error, nullptr) << c.message;
    EXPECT_EQ(error->code, c.code) << c.message;
    EXPECT_EQ(error->message, c.message);
  }
}

TEST(ClientHandshakeTest, EachWrongSecondMessageEndsTheAttemptWithItsCode) {
  const struct {
    Message received;
    ErrorCode code;
    const char* message;
  } cases[] = {
      {protocol::ErrorMessage{ErrorCode::AuthFailed, "the handshake proof does not match this server's token"},
       ErrorCode::AuthFailed,
       "the server refused the handshake: the handshake proof does not match this server's token"},
      {protocol::Challenge{}, ErrorCode::UnexpectedMessage, "expected Welcome, got Challenge"},
  };
  for (const auto& c : cases) {
    auto steps = handshake();
    steps.answer(protocol::Challenge{kServerNonce, "aquapoold"});
    const auto refused = steps.check(c.received);
    ASSERT_TRUE(refused) << c.message;
    EXPECT_EQ(refused->code, c.code) << c.message;
    EXPECT_EQ(refused->message, c.message);
  }
}

}  // namespace
}  // namespace aquapool::client::tcp
