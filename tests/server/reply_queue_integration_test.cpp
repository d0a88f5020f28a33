// The per-connection reply cap: a client that sends requests but never reads the
// replies makes the server stop reading from it (instead of queueing without bound),
// and the stall is counted as a breach of the reply queue limit.

#include <gtest/gtest.h>

#include <thread>

#include "raw_client.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::test {
namespace {

double stat_value(const protocol::Stats& stats, const std::string& name) {
  for (const auto& e : stats.entries) {
    if (e.name == name) return e.value;
  }
  return 0;
}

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
  const auto deadline = std::chrono::steady_clock::now() + 10s;  // a hang guard only
  double breaches = 0;
  while (breaches == 0 && std::chrono::steady_clock::now() < deadline) {
    const auto stats = observer.call(protocol::StatsRequest{});
    ASSERT_TRUE(std::holds_alternative<protocol::Stats>(stats));
    breaches = stat_value(std::get<protocol::Stats>(stats), "aquapool_limit_breaches_total{limit=\"reply_queue\"}");
    if (breaches == 0) std::this_thread::sleep_for(20ms);
  }
  EXPECT_GE(breaches, 1u);  // once per stall; a stall may end and start again while the kernel buffers fill
  // The observer was served throughout; the greedy client still gets every reply once it reads.
  for (std::uint32_t i = 0; i < 40; ++i) {
    const auto envelope = greedy.receive();
    EXPECT_EQ(envelope.request_id, 100 + i);
    EXPECT_TRUE(std::holds_alternative<protocol::Snapshot>(envelope.message));
  }
}

}  // namespace
}  // namespace aquapool::test
