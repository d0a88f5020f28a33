// The client library against real aquapoold child processes on 127.0.0.1, in what
// only the TCP transport has: a server that serialises two writers of one pool (over
// DDS each pool has one writer), the token handshake and role rights (the DDS
// transport enforces none yet, docs/DDS.md), reconnect to a restarted server (over
// DDS there is no server to restart). What both transports share is the
// parameterised suite in client_transport_integration_test.cpp. Timeouts are hang
// guards only.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "client/client.hpp"
#include "pools/elements.hpp"
#include "tests/integration/commit_observer.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::client {
namespace {

using namespace std::chrono_literals;
using protocol::ErrorCode;
using protocol::ProtocolError;
using test::ServerProcess;
using namespace test_support;

const std::string kToken = "integration-secret";

// "scene" is declared, so it exists again after a restart; "viewer" may only read.
const std::string kConfig = R"({
  "pools": [{"name": "scene", "kind": "data", "element_count": 16, "element_size": 32}],
  "roles": {
    "writer": {"read": ["*"], "write": ["*"], "allocate": true},
    "node": {"read": ["*"]},
    "viewer": {"read": ["*"]}
  }
})";

ClientOptions options_for(const ServerProcess& server, const std::string& name, const std::string& role) {
  auto options = test::client_options(server.port(), role, name);
  options.token = kToken;
  return options;
}

class ClientIntegrationTest : public ::testing::Test {
 protected:
  ServerProcess server{{.config_json = kConfig, .token = kToken}};
};

TEST_F(ClientIntegrationTest, TwoWritersThirtySubscribersAllEndAtTheFinalState) {
  constexpr int kSubscribers = 30;
  constexpr int kCommitsPerWriter = 150;
  constexpr int kReaderThreads = 3;

  std::vector<std::unique_ptr<Client>> subscribers;
  std::vector<std::unique_ptr<Observed>> observed;
  for (int i = 0; i < kSubscribers; ++i) {
    subscribers.push_back(std::make_unique<Client>(options_for(server, "node-" + std::to_string(i), "node")));
    observed.push_back(std::make_unique<Observed>());
    subscribers.back()->subscribe(subscribers.back()->attach("scene"), observed.back()->callback());
  }

  // A few render-thread style readers poll their replica without locks meanwhile.
  std::atomic<bool> writing{true};
  std::atomic<std::size_t> torn_reads{0};
  std::atomic<std::size_t> reads{0};
  std::vector<std::thread> readers;
  for (int r = 0; r < kReaderThreads; ++r) {
    readers.emplace_back([&, r] {
      auto& subscriber = *subscribers[static_cast<std::size_t>(r)];
      auto reader = subscriber.reader(subscriber.attach("scene"));
      std::uint64_t last = 0;
      while (writing.load()) {
        const auto& now = reader.acquire();
        if (std::isnan(uniform_value(now)) || now.version() < last) ++torn_reads;
        last = now.version();
        ++reads;
        std::this_thread::sleep_for(100us);
      }
    });
  }

  std::mutex acks_mutex;
  std::map<std::uint64_t, float> value_of_version;
  std::vector<std::thread> writers;
  for (int w = 0; w < 2; ++w) {
    writers.emplace_back([&, w] {
      Client writer(options_for(server, "writer-" + std::to_string(w), "writer"));
      const auto scene = writer.attach("scene");
      for (int i = 1; i <= kCommitsPerWriter; ++i) {
        const float value = static_cast<float>((w + 1) * 100000 + i);
        const auto ack = writer.write(scene, uniform_batch(value));
        std::lock_guard lock(acks_mutex);
        value_of_version[ack.version] = value;
      }
    });
  }
  for (auto& t : writers) t.join();
  ASSERT_EQ(value_of_version.size(), 2u * kCommitsPerWriter) << "two commits got the same version";
  const auto [final_version, final_value] = *value_of_version.rbegin();

  for (int i = 0; i < kSubscribers; ++i) {
    auto& seen = *observed[static_cast<std::size_t>(i)];
    ASSERT_TRUE(seen.wait_for_version(final_version)) << "subscriber " << i << " never reached version " << final_version;
    std::lock_guard lock(seen.mutex);
    EXPECT_EQ(seen.versions.back(), final_version) << "subscriber " << i;
    EXPECT_EQ(seen.last_value, final_value) << "subscriber " << i;
    EXPECT_EQ(seen.torn, 0u) << "subscriber " << i << " saw half a commit";
    EXPECT_EQ(seen.backwards, 0u) << "subscriber " << i << " saw a version go backwards";
  }
  writing.store(false);
  for (auto& t : readers) t.join();
  EXPECT_EQ(torn_reads.load(), 0u);
  EXPECT_GT(reads.load(), 0u);
  for (int r = 0; r < kReaderThreads; ++r) {
    auto& subscriber = *subscribers[static_cast<std::size_t>(r)];
      auto reader = subscriber.reader(subscriber.attach("scene"));
    EXPECT_EQ(reader.acquire().version(), final_version);
    EXPECT_EQ(uniform_value(reader.acquire()), final_value);
  }
}

TEST_F(ClientIntegrationTest, WrongTokenIsRefusedBeforeAnyPoolOperation) {
  auto options = options_for(server, "intruder", "writer");
  options.token = "not-the-token";
  try {
    Client client(options);
    FAIL() << "connected with the wrong token";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), ErrorCode::AuthFailed);
    EXPECT_NE(std::string(e.what()).find("proof does not match"), std::string::npos) << e.what();
  }
}

TEST_F(ClientIntegrationTest, ReadOnlyRolesWriteIsRefusedAndChangesNothing) {
  Client writer(options_for(server, "writer", "writer"));
  const auto scene = writer.attach("scene");
  writer.write(scene, uniform_batch(7.0f));

  Client viewer(options_for(server, "viewer", "viewer"));
  const auto viewed = viewer.attach("scene");
  try {
    viewer.write(viewed, uniform_batch(666.0f));
    FAIL() << "a read-only role wrote";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), ErrorCode::PermissionDenied);
    EXPECT_NE(std::string(e.what()).find("may not write pool 'scene'"), std::string::npos) << e.what();
  }
  viewer.subscribe(viewed);
  auto reader = viewer.reader(viewed);
  EXPECT_EQ(reader.acquire().version(), 1u);
  EXPECT_EQ(uniform_value(reader.acquire()), 7.0f);
}

TEST(ClientKeepAliveIntegrationTest, AListenerOnTheServersClockStaysConnectedPastTheIdleTimeout) {
  // On the server's own clock the client pings only its first burst; what keeps a
  // connection that only listens open is the keep-alive the server's Welcome asks for.
  ServerProcess server{{.config_json = kConfig, .token = kToken, .extra_args = {"--idle-timeout-ms", "1500"}}};
  std::atomic<int> drops{0};
  auto node_options = options_for(server, "node", "node");
  node_options.on_connection = [&drops](const ConnectionEvent& e) {
    if (e.state == ConnectionState::Disconnected) drops += 1;
  };
  Client node(node_options);
  ASSERT_TRUE(node.clock_estimate().same_clock);
  Observed seen;
  node.subscribe(node.attach("scene"), seen.callback());
  // Two idle timeouts with nothing to read and nothing asked (the keep-alive goes out
  // every 500 ms; the server would close it after 1.5 s).
  std::this_thread::sleep_for(3200ms);
  Client writer(options_for(server, "writer", "writer"));
  writer.write(writer.attach("scene"), uniform_batch(4.0f));
  EXPECT_TRUE(seen.wait_for_value(4.0f));
  EXPECT_EQ(drops.load(), 0) << "the server closed the listener as idle";
  EXPECT_EQ(node.clock_estimate().samples, 8u) << "the listener went on pinging its clock";
}

TEST_F(ClientIntegrationTest, SubscriptionResumesAfterTheServerRestarts) {
  std::mutex events_mutex;
  std::vector<ConnectionEvent> events;
  auto node_options = options_for(server, "node", "node");
  node_options.on_connection = [&](const ConnectionEvent& e) {
    std::lock_guard lock(events_mutex);
    events.push_back(e);
  };
  Client node(node_options);
  Observed seen;
  const auto scene = node.attach("scene");
  node.subscribe(scene, seen.callback());

  auto writer_options = options_for(server, "writer", "writer");
  writer_options.request_timeout = 500ms;
  Client writer(writer_options);
  writer.write(writer.attach("scene"), uniform_batch(1.0f));
  ASSERT_TRUE(seen.wait_for_value(1.0f));

  server.stop();
  // No silent queue: a write while the server is away fails once the request
  // timeout has passed, or at once when it was sent before the writer saw the drop.
  const auto away = [](ErrorCode code) { return code == ErrorCode::Timeout || code == ErrorCode::ConnectionClosed; };
  try {
    writer.write(scene, uniform_batch(2.0f));
    FAIL() << "a write to a stopped server succeeded";
  } catch (const ProtocolError& e) {
    EXPECT_TRUE(away(e.code())) << e.what();
  }

  server.restart();
  // The writer reconnects in the background; write until it is back.
  std::optional<ErrorCode> other_failure;
  ASSERT_TRUE(test::eventually("a write to the restarted server", [&] {
    try {
      writer.write(scene, uniform_batch(3.0f));
      return true;
    } catch (const ProtocolError& e) {
      if (!away(e.code())) other_failure = e.code();
      return other_failure.has_value();
    }
  }));
  ASSERT_FALSE(other_failure) << "a write failed with " << protocol::error_code_name(*other_failure);
  ASSERT_TRUE(seen.wait_for_value(3.0f)) << "the subscription did not resume after the restart";
  EXPECT_EQ(seen.torn, 0u);

  // The connection event may be delivered just after the resubscribed data: wait
  // for it (hang-guarded) rather than race it.
  auto reconnected_after_drop = [&] {
    std::lock_guard lock(events_mutex);
    const auto dropped = std::find_if(events.begin(), events.end(),
                                      [](const ConnectionEvent& e) { return e.state == ConnectionState::Disconnected; });
    return dropped != events.end() && std::any_of(dropped, events.end(), [](const ConnectionEvent& e) {
             return e.state == ConnectionState::Connected && e.reconnected;
           });
  };
  EXPECT_TRUE(test::eventually("a Disconnected then a Connected(reconnected) event", reconnected_after_drop));
}

}  // namespace
}  // namespace aquapool::client
