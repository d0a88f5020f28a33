// The per-connection reply cap: a client that sends requests but never reads the
// replies makes the server stop reading from it (instead of queueing without bound),
// and the stall is counted as a breach of the reply queue limit.

#include <gtest/gtest.h>

#include "tests/server/raw_client.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::test {
namespace {

using namespace std::chrono_literals;

TEST(ReplyQueueIntegrationTest, AClientThatNeverReadsIsThrottledAndCounted) {
  ServerProcess server;
  RawClient greedy(server.port(), 4096);
  ASSERT_TRUE(std::holds_alternative<protocol::Welcome>(greedy.handshake("", "greedy", "writer")));
  const auto reply = greedy.call(protocol::Allocate{"big", protocol::PoolKind::Data, 1000, 512});
  ASSERT_TRUE(std::holds_alternative<protocol::PoolInfo>(reply));
  const auto pool_id = std::get<protocol::PoolInfo>(reply).pool_id;
  // Each Subscribe is answered with a 512 KB snapshot; none is read.
  for (std::uint32_t i = 0; i < 40; ++i) greedy.send(100 + i, protocol::Subscribe{pool_id});

  RawClient observer(server.port());
  ASSERT_TRUE(std::holds_alternative<protocol::Welcome>(observer.handshake("", "observer", "node")));
  // At least once: once per stall, and a stall may end and start again while the kernel buffers fill.
  EXPECT_TRUE(eventually("a breach of the reply queue limit", [&] {
    return server_stat(observer, "aquapool_limit_breaches_total{limit=\"reply_queue\"}") >= 1;
  }, {.interval = 20ms}));
  // The observer was served throughout; the greedy client still gets every reply once it reads.
  for (std::uint32_t i = 0; i < 40; ++i) {
    const auto envelope = greedy.receive();
    EXPECT_EQ(envelope.request_id, 100 + i);
    EXPECT_TRUE(std::holds_alternative<protocol::Snapshot>(envelope.message));
  }
}

}  // namespace
}  // namespace aquapool::test
