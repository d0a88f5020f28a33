// The table of requests a caller thread sent itself: ids apart from the request
// table's, each reply to the caller that waits for it, exactly once.

#include "client/tcp/direct_calls.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace aquapool::client::tcp {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

protocol::Message ack_of(std::uint64_t version) { return protocol::WriteAck{1, version, 0}; }

std::uint64_t version_of(const std::optional<protocol::Message>& message) {
  return std::get<protocol::WriteAck>(message.value()).version;
}

TEST(DirectCallsTest, IdsLieAboveTheRequestTablesAndEachReplyReachesItsOwnCaller) {
  DirectCalls calls;
  auto first = std::make_shared<Reply>();
  auto second = std::make_shared<Reply>();
  const auto first_id = calls.add(first);
  const auto second_id = calls.add(second);
  EXPECT_TRUE(DirectCalls::owns(first_id));
  EXPECT_TRUE(DirectCalls::owns(second_id));
  EXPECT_NE(first_id, second_id);
  EXPECT_FALSE(DirectCalls::owns(kFirstDirectId - 1));
  RequestTable table("server");
  EXPECT_FALSE(DirectCalls::owns(table.next_id()));

  EXPECT_TRUE(calls.resolve(second_id, ack_of(2)));
  EXPECT_TRUE(calls.resolve(first_id, ack_of(1)));
  EXPECT_EQ(version_of(first->wait_until(Clock::now())), 1u);
  EXPECT_EQ(version_of(second->wait_until(Clock::now())), 2u);
  EXPECT_FALSE(calls.resolve(first_id, ack_of(3))) << "a second reply to the same id";
}

TEST(DirectCallsTest, AForgottenCallTakesNoReplyAndForgettingAnAnsweredOneSaysSo) {
  DirectCalls calls;
  auto reply = std::make_shared<Reply>();
  const auto id = calls.add(reply);
  EXPECT_TRUE(calls.forget(id));
  EXPECT_FALSE(calls.resolve(id, ack_of(1)));
  EXPECT_FALSE(reply->wait_until(Clock::now()).has_value());

  auto answered = std::make_shared<Reply>();
  const auto answered_id = calls.add(answered);
  EXPECT_TRUE(calls.resolve(answered_id, ack_of(5)));
  EXPECT_FALSE(calls.forget(answered_id)) << "its reply is there to take";
  EXPECT_EQ(version_of(answered->wait_until(Clock::now())), 5u);
}

TEST(DirectCallsTest, FailingAllAnswersEveryWaitingCallerWithTheError) {
  DirectCalls calls;
  std::vector<std::shared_ptr<Reply>> replies;
  for (int i = 0; i < 3; ++i) calls.add(replies.emplace_back(std::make_shared<Reply>()));
  calls.fail_all({protocol::ErrorCode::ConnectionClosed, "gone"});
  for (const auto& reply : replies) {
    const auto message = reply->wait_until(Clock::now());
    ASSERT_TRUE(message.has_value());
    EXPECT_EQ(std::get<protocol::ErrorMessage>(*message).code, protocol::ErrorCode::ConnectionClosed);
  }
}

TEST(DirectCallsTest, AReplyIsSetOnceAndWakesTheThreadWaitingForIt) {
  auto reply = std::make_shared<Reply>();
  std::thread setter([reply] { reply->set(ack_of(9)); });
  // A hang guard only: the reply is set long before.
  const auto message = reply->wait_until(Clock::now() + 30s);
  setter.join();
  EXPECT_EQ(version_of(message), 9u);
  EXPECT_FALSE(reply->set(ack_of(10)));
}

}  // namespace
}  // namespace aquapool::client::tcp
