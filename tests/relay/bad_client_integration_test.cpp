// Bad clients on a live server while a good one works: each bad connection is
// closed or refused by the server (within a hang guard), and the good client's
// writes and updates all go through. How much the bad ones cost the good one's
// latency is measured by `aquapool-bench badclients`, not asserted here.

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "bench/faults/bad_clients.hpp"
#include "client/client.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::bench::faults {
namespace {

using namespace std::chrono_literals;

client::ClientOptions to(std::uint16_t port, const std::string& role) {
  client::ClientOptions o;
  o.port = port;
  o.role = role;
  o.client_name = "good-" + role;
  return o;
}

TEST(BadClientIntegrationTest, EveryBadConnectionIsClosedAndTheGoodClientIsServedThroughout) {
  test::ServerProcess server({.extra_args = {"--max-connections", "16", "--handshake-timeout-ms", "300"}});
  client::Client writer(to(server.port(), "writer"));
  const auto pool = writer.allocate("good", protocol::PoolKind::Data, 4, 16);
  std::atomic<std::uint64_t> seen{0};
  client::Client subscriber(to(server.port(), "node"));
  subscriber.subscribe(subscriber.attach("good"), [&](const pools::Pool& state, const protocol::Update&) {
    seen = state.version();
  });

  const std::vector<BadClientKind> kinds{BadClientKind::OversizedLength, BadClientKind::Garbage,
                                         BadClientKind::SilentHandshake, BadClientKind::ConnectionFlood};
  BadClients bad(server.port(), kinds, 24);
  std::uint64_t last = 0;
  for (int i = 0; i < 200; ++i) {
    last = writer.write_element(pool, 1, std::vector<std::byte>(16, std::byte{static_cast<unsigned char>(i)})).version;
    std::this_thread::sleep_for(10ms);
  }
  std::this_thread::sleep_for(500ms);  // a silent handshake's timeout comes round at least once
  bad.stop();

  EXPECT_EQ(last, 200u);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (seen.load() != last && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  EXPECT_EQ(seen.load(), last);
  for (const auto kind : {BadClientKind::OversizedLength, BadClientKind::Garbage, BadClientKind::SilentHandshake}) {
    SCOPED_TRACE(bad_client_name(kind));
    EXPECT_GT(bad.counts(kind).closed_by_server.load(), 0u);
    EXPECT_EQ(bad.counts(kind).unanswered.load(), 0u) << "the server left a bad connection open";
  }
  EXPECT_GT(bad.counts(BadClientKind::ConnectionFlood).refused.load(), 0u) << "the flood never hit the limit";
  EXPECT_TRUE(subscriber.connected());
  EXPECT_TRUE(writer.connected());
}

}  // namespace
}  // namespace aquapool::bench::faults
