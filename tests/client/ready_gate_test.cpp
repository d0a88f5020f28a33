// Where callers wait for the TCP transport's connection, without a socket: open,
// shut while it reconnects, given up, closed.

#include "client/tcp/ready_gate.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace aquapool::client::tcp {
namespace {

using namespace std::chrono_literals;
using protocol::ErrorCode;
using protocol::ProtocolError;
using Clock = ReadyGate::Clock;

struct Outcome {
  bool passed = false;
  ErrorCode code = ErrorCode::Internal;
  std::string message;
};

Outcome wait(const ReadyGate& gate, Clock::time_point deadline) {
  try {
    gate.wait(deadline, 2000ms, "WriteBatch");
    return {true, ErrorCode::Internal, ""};
  } catch (const ProtocolError& e) {
    return {false, e.code(), e.what()};
  }
}

const protocol::Error kDropped{ErrorCode::Timeout, "connecting to 127.0.0.1:7400 took longer than 2000 ms"};

TEST(ReadyGateTest, EachStateOfTheGateGivesWaitersItsAnswer) {
  const struct {
    const char* state;
    std::function<void(ReadyGate&)> reach;
    bool passes;
    ErrorCode code;
    const char* message;
  } cases[] = {
      {"open", [](ReadyGate& g) { g.open(); }, true, ErrorCode::Internal, ""},
      {"never opened", [](ReadyGate&) {}, false, ErrorCode::Timeout,
       "timeout: WriteBatch failed: not connected to 127.0.0.1:7400 within 2000 ms (not connected yet)"},
      {"shut, reconnecting", [](ReadyGate& g) { g.open(); g.shut(kDropped, false); }, false, ErrorCode::Timeout,
       "timeout: WriteBatch failed: not connected to 127.0.0.1:7400 within 2000 ms (timeout: connecting to "
       "127.0.0.1:7400 took longer than 2000 ms)"},
      {"open again", [](ReadyGate& g) { g.shut(kDropped, false); g.open(); }, true, ErrorCode::Internal, ""},
      {"closed", [](ReadyGate& g) { g.open(); g.close(); }, false, ErrorCode::ShuttingDown,
       "shutting_down: WriteBatch failed: the client is closed"},
  };
  for (const auto& c : cases) {
    ReadyGate gate("127.0.0.1:7400");
    c.reach(gate);
    // A deadline already passed: the answer must not depend on waiting.
    const auto outcome = wait(gate, Clock::now() - 1ms);
    EXPECT_EQ(outcome.passed, c.passes) << c.state;
    EXPECT_EQ(gate.is_open(), c.passes) << c.state;
    if (!c.passes) {
      EXPECT_EQ(outcome.code, c.code) << c.state;
      EXPECT_EQ(outcome.message, c.message) << c.state;
    }
  }
}

TEST(ReadyGateTest, AGateGivenUpOnAnswersAtOnceInsteadOfAtTheDeadline) {
  ReadyGate gate("127.0.0.1:7400");
  gate.open();
  gate.shut({ErrorCode::ConnectionClosed, "the server closed the connection"}, /*gave_up=*/true);
  const auto outcome = wait(gate, Clock::now() + 1h);  // would hang if it waited for the deadline
  EXPECT_FALSE(outcome.passed);
  EXPECT_EQ(outcome.code, ErrorCode::ConnectionClosed);
  EXPECT_NE(
      outcome.message.find("disconnected from 127.0.0.1:7400 (connection_closed: the server closed the connection)"),
      std::string::npos)
      << outcome.message;
}

TEST(ReadyGateTest, ClosingTwiceSaysItWasClosedAlready) {
  ReadyGate gate("127.0.0.1:7400");
  EXPECT_TRUE(gate.close());
  EXPECT_FALSE(gate.close());
}

TEST(ReadyGateTest, AWaitingCallerGoesOnOnceTheGateOpens) {
  ReadyGate gate("127.0.0.1:7400");
  Outcome outcome;
  std::thread caller([&] { outcome = wait(gate, Clock::now() + 1h); });  // the deadline is only a hang guard
  gate.open();
  caller.join();
  EXPECT_TRUE(outcome.passed) << outcome.message;
}

}  // namespace
}  // namespace aquapool::client::tcp
