// Resumable subscriptions over a real connection cut: a client that reconnects sends
// the version it holds and gets only what changed since, or — when the server's
// history no longer reaches back — a full snapshot, and the Resumed reply says which.

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <mutex>

#include "client/client.hpp"
#include "relay/relay.hpp"
#include "server/change_history.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::relay {
namespace {

client::ClientOptions to(std::uint16_t port, const std::string& role) {
  return test::client_options(port, role, "resume-" + role);
}

std::vector<std::byte> floats(float value) {
  std::vector<std::byte> bytes(16);
  for (int i = 0; i < 4; ++i) std::memcpy(bytes.data() + i * 4, &value, 4);
  return bytes;
}

// The updates a subscriber saw after its reconnect.
struct AfterReconnect {
  std::mutex mutex;
  bool reconnected = false;
  std::vector<protocol::Update> updates;
};

class ResumeIntegrationTest : public ::testing::Test {
 protected:
  // Cuts the subscriber's connection and keeps it away (a blackhole stalls the new
  // handshake) while `while_away` commits; then lets it back and waits for it to
  // hold the writer's final version. Returns the updates it saw after reconnecting.
  std::vector<protocol::Update> cut_and_resume(std::uint32_t elements, const std::function<void(client::Client&,
                                                                                       const client::PoolHandle&)>& while_away) {
    client::Client writer(to(server_.port(), "writer"));
    const auto pool = writer.allocate("resumed", protocol::PoolKind::Data, elements, 16);
    for (std::uint32_t i = 0; i < elements; ++i) writer.write_element(pool, i, floats(1));

    AfterReconnect seen;
    auto options = to(relay_.port(), "node");
    options.on_connection = [&](const client::ConnectionEvent& e) {
      if (e.state == client::ConnectionState::Disconnected) {
        std::lock_guard lock(seen.mutex);
        seen.reconnected = true;
      }
    };
    std::atomic<std::uint64_t> held{0};
    client::Client subscriber(options);
    subscriber.subscribe(subscriber.attach("resumed"), [&](const pools::Pool& state, const protocol::Update& update) {
      held = state.version();
      std::lock_guard lock(seen.mutex);
      if (seen.reconnected) seen.updates.push_back(update);
    });

    relay_.set_faults({.blackhole = true});
    relay_.cut();
    while_away(writer, pool);
    const auto final_version = writer.attach("resumed").info_at_attach().version;
    relay_.set_faults({});
    EXPECT_TRUE(test::eventually("the subscriber holds the writer's final version",
                                 [&] { return held.load() == final_version; }));
    std::lock_guard lock(seen.mutex);
    return seen.updates;
  }

  test::ServerProcess server_;
  Relay relay_{{.target_port = server_.port()}};
};

TEST_F(ResumeIntegrationTest, AReconnectingSubscriberGetsOnlyWhatChangedSinceItsVersion) {
  const auto updates = cut_and_resume(64, [](client::Client& writer, const client::PoolHandle& pool) {
    for (int i = 0; i < 5; ++i) writer.write_element(pool, 3, floats(static_cast<float>(10 + i)));
    writer.write_element(pool, 40, floats(99));
  });
  ASSERT_FALSE(updates.empty());
  const auto& first = updates.front();
  EXPECT_EQ(first.commits, 6u) << "the resume covers the six commits it missed";
  ASSERT_EQ(first.ranges.size(), 2u);
  EXPECT_EQ(first.ranges[0].first, 3u);
  EXPECT_EQ(first.ranges[0].count, 1u);
  EXPECT_EQ(first.ranges[1].first, 40u);
  EXPECT_EQ(first.ranges[1].count, 1u);
  float value = 0;
  std::memcpy(&value, first.ranges[0].bytes.data(), 4);
  EXPECT_EQ(value, 14.0f) << "the current value, not the first missed one";
}

TEST_F(ResumeIntegrationTest, ASubscriberOlderThanTheHistoryGetsAFullSnapshot) {
  const auto updates = cut_and_resume(8, [](client::Client& writer, const client::PoolHandle& pool) {
    for (std::size_t i = 0; i <= server::ChangeHistory::kMaxCommits; ++i) {
      writer.write_element(pool, 1, floats(static_cast<float>(i)));
    }
  });
  ASSERT_FALSE(updates.empty());
  EXPECT_EQ(updates.front().commits, 0u) << "a snapshot (commits 0), not a partial change set";
  ASSERT_EQ(updates.front().ranges.size(), 1u);
  EXPECT_EQ(updates.front().ranges[0].count, 8u);
}

}  // namespace
}  // namespace aquapool::relay
