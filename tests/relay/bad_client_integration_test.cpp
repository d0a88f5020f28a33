// Bad clients on a live server while a good one works: each bad connection is
// closed or refused by the server (within a hang guard), and the good client's
// writes and updates all go through. How much the bad ones cost the good one's
// latency is measured by `aquapool-bench badclients`, not asserted here.

#include <gtest/gtest.h>

#include <atomic>

#include "bench/faults/bad_clients.hpp"
#include "client/client.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::bench::faults {
namespace {

using namespace std::chrono_literals;
using test::eventually;

client::ClientOptions to(std::uint16_t port, const std::string& role) {
  return test::client_options(port, role, "good-" + role);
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

  const std::vector<BadClientKind> closed_kinds{BadClientKind::OversizedLength, BadClientKind::Garbage,
                                                BadClientKind::SilentHandshake};
  std::vector<BadClientKind> kinds = closed_kinds;
  kinds.push_back(BadClientKind::ConnectionFlood);
  BadClients bad(server.port(), kinds, 24);
  // The good client writes while the bad ones run, until the server has answered
  // every kind: a silent handshake once its timeout came round, the flood at the limit.
  const auto every_kind_answered = [&] {
    for (const auto kind : closed_kinds) {
      if (bad.counts(kind).closed_by_server.load() == 0) return false;
    }
    return bad.counts(BadClientKind::ConnectionFlood).refused.load() > 0;
  };
  std::uint64_t writes = 0;
  std::uint64_t last = 0;
  const auto answered = eventually("the server to answer every kind of bad client while 50 writes go through", [&] {
    last = writer.write_element(pool, 1, std::vector<std::byte>(16, std::byte{static_cast<unsigned char>(writes)})).version;
    ++writes;
    return writes >= 50 && every_kind_answered();
  }, {.interval = 10ms});
  bad.stop();

  EXPECT_TRUE(answered);
  EXPECT_EQ(last, writes) << "a good write was lost";
  EXPECT_TRUE(eventually("the subscriber holds the last write", [&] { return seen.load() == last; }));
  for (const auto kind : closed_kinds) {
    SCOPED_TRACE(bad_client_name(kind));
    EXPECT_EQ(bad.counts(kind).unanswered.load(), 0u) << "the server left a bad connection open";
  }
  EXPECT_TRUE(subscriber.connected());
  EXPECT_TRUE(writer.connected());
}

}  // namespace
}  // namespace aquapool::bench::faults
