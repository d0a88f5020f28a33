// The Client facade over a fake transport: what it does with snapshots, updates,
// reconnect snapshots, writes and clock samples, without any network.

#include "client/client.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <thread>

#include "pools/elements.hpp"

namespace aquapool::client {
namespace {

using protocol::ErrorCode;
using protocol::ProtocolError;

constexpr std::int64_t kServerAhead = 5'000'000;

class FakeTransport final : public Transport {
 public:
  std::map<std::string, protocol::PoolInfo> pools;
  std::map<std::string, SubscriptionHandlers> subscriptions;
  std::map<std::string, protocol::Snapshot> snapshots;
  std::vector<protocol::WriteBatch> writes;
  std::optional<protocol::Error> fail_writes;
  std::atomic<int> pings = 0;
  bool same_clock = false;  // the pongs say the server runs on this process's clock

  void connect() override {}
  void close() override {}
  bool connected() const override { return true; }
  void set_connection_handler(std::function<void(const ConnectionEvent&)>) override {}

  protocol::PoolInfo allocate(const protocol::Allocate& r) override {
    protocol::PoolInfo info{static_cast<std::uint32_t>(pools.size()), r.name, r.kind,
                            r.element_size == 0 ? 16u : r.element_size, r.element_count, 0};
    pools[r.name] = info;
    protocol::Snapshot s;
    s.pool = info;
    s.data.assign(std::size_t{info.element_size} * info.element_count, std::byte{0});
    snapshots[r.name] = s;
    return info;
  }
  protocol::PoolInfo attach(const std::string& name) override {
    if (!pools.contains(name)) throw ProtocolError(ErrorCode::UnknownPool, "no pool '" + name + "'");
    return pools.at(name);
  }
  std::vector<protocol::PoolInfo> list_pools() override { return {}; }
  std::vector<protocol::StatsEntry> stats() override { return {}; }
  void subscribe(const std::string& pool, SubscriptionHandlers handlers) override {
    handlers.on_snapshot(snapshots.at(pool), false);
    subscriptions[pool] = std::move(handlers);
  }
  void unsubscribe(const std::string& pool) override { subscriptions.erase(pool); }
  protocol::WriteAck write(const std::string& pool, std::int64_t present_at_ns,
                           std::vector<protocol::ElementRange> ranges) override {
    if (fail_writes) throw ProtocolError(fail_writes->code, fail_writes->message);
    writes.push_back({pools.at(pool).pool_id, present_at_ns, std::move(ranges)});
    return {pools.at(pool).pool_id, writes.size(), 1234};
  }
  ClockSample clock_ping() override {
    const std::int64_t ping = ++pings;
    // A slow first leg on every other ping; the fast ones reveal the true offset.
    const std::int64_t t1 = 1'000'000'000 + ping * 10'000'000;
    const std::int64_t up = ping % 2 == 0 ? 4'000'000 : 100'000;
    return {t1, t1 + up + kServerAhead, t1 + up + kServerAhead + 1000, t1 + up + 1000 + 100'000, same_clock};
  }
  std::optional<protocol::BarrierRelease> barrier(const protocol::BarrierArrive& arrive,
                                                  std::chrono::milliseconds) override {
    return protocol::BarrierRelease{arrive.group, arrive.frame, arrive.version, 99, arrive.expected};
  }

  // What the event thread would do when an update arrives.
  void push(const std::string& pool, const protocol::Update& update) { subscriptions.at(pool).on_update(update); }
  void resync(const std::string& pool, const protocol::Snapshot& snapshot) {
    subscriptions.at(pool).on_snapshot(snapshot, true);
  }
};

protocol::Update fill(std::uint64_t version, float value, std::uint32_t count = 4) {
  protocol::Update u;
  u.version = version;
  std::vector<float> floats(4 * count, value);
  u.ranges.push_back({0, count, pools::encode_floats(floats)});
  return u;
}

class ClientTest : public ::testing::Test {
 protected:
  FakeTransport* fake = nullptr;
  std::unique_ptr<Client> client;

  void SetUp() override {
    auto transport = std::make_unique<FakeTransport>();
    fake = transport.get();
    ClientOptions options;
    options.clock_interval = std::chrono::hours(1);  // only the startup burst
    client = std::make_unique<Client>(options, std::move(transport));
  }
};

TEST_F(ClientTest, SubscribeHasTheSnapshotInTheReplicaWhenItReturns) {
  const auto pool = client->allocate("scene", protocol::PoolKind::Data, 4);
  fake->snapshots["scene"].pool.version = 17;
  client->subscribe(pool);
  auto reader = client->reader(pool);
  EXPECT_EQ(reader.acquire().version(), 17u);
  EXPECT_EQ(reader.acquire().info().name, "scene");
}

TEST_F(ClientTest, CallbackSeesTheStateAfterEachNewerUpdate) {
  const auto pool = client->allocate("scene", protocol::PoolKind::Data, 4);
  std::vector<std::pair<std::uint64_t, float>> seen;
  client->subscribe(pool, [&](const pools::Pool& state, const protocol::Update& update) {
    seen.emplace_back(update.version, pools::decode_floats(state.element(3))[0]);
  });
  fake->push("scene", fill(1, 1.5f));
  fake->push("scene", fill(1, 9.0f));  // not newer: neither applied nor reported
  fake->push("scene", fill(3, 2.5f));
  const std::vector<std::pair<std::uint64_t, float>> expected{{0, 0.0f}, {1, 1.5f}, {3, 2.5f}};
  EXPECT_EQ(seen, expected);  // the first entry is the subscribe snapshot
  EXPECT_EQ(client->reader(pool).acquire().version(), 3u);
}

TEST_F(ClientTest, SnapshotsReachTheCallbackAsUpdatesWithZeroCommits) {
  const auto pool = client->allocate("scene", protocol::PoolKind::Data, 4);
  std::vector<protocol::Update> seen;
  client->subscribe(pool, [&](const pools::Pool&, const protocol::Update& update) { seen.push_back(update); });
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].commits, 0u);
  ASSERT_EQ(seen[0].ranges.size(), 1u);
  EXPECT_EQ(seen[0].ranges[0].count, 4u);
}

TEST_F(ClientTest, ReconnectSnapshotFromARestartedServerIsTakenEvenIfOlder) {
  const auto pool = client->allocate("scene", protocol::PoolKind::Data, 4);
  client->subscribe(pool);
  fake->push("scene", fill(8, 8.0f));
  auto restarted = fake->snapshots["scene"];
  restarted.pool.version = 2;
  restarted.pool.pool_id = 42;  // a new server may number its pools differently
  fake->resync("scene", restarted);
  auto reader = client->reader(pool);
  EXPECT_EQ(reader.acquire().version(), 2u);
  EXPECT_EQ(pools::decode_floats(reader.acquire().element(0))[0], 0.0f);
  fake->push("scene", fill(3, 3.0f));  // the new epoch's updates apply again
  EXPECT_EQ(reader.acquire().version(), 3u);
}

TEST_F(ClientTest, SubscribingTwiceIsRefused) {
  const auto pool = client->allocate("scene", protocol::PoolKind::Data, 4);
  client->subscribe(pool);
  try {
    client->subscribe(pool);
    FAIL() << "second subscribe accepted";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
  }
}

TEST_F(ClientTest, ReaderNeedsASubscription) {
  const auto pool = client->allocate("scene", protocol::PoolKind::Data, 4);
  try {
    client->reader(pool);
    FAIL() << "reader without subscription";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("not subscribed to pool 'scene'"), std::string::npos);
  }
}

TEST_F(ClientTest, WriteElementSendsOneRangeByPoolName) {
  const auto pool = client->allocate("scene", protocol::PoolKind::Data, 4);
  const float values[] = {1, 2, 3, 4};
  const auto ack = client->write_element(pool, 2, pools::encode_floats(values), 777);
  EXPECT_EQ(ack.version, 1u);
  ASSERT_EQ(fake->writes.size(), 1u);
  EXPECT_EQ(fake->writes[0].present_at_ns, 777);
  ASSERT_EQ(fake->writes[0].ranges.size(), 1u);
  EXPECT_EQ(fake->writes[0].ranges[0].first, 2u);
  EXPECT_EQ(fake->writes[0].ranges[0].count, 1u);
}

TEST_F(ClientTest, WriteErrorsCarryTheServersCode) {
  const auto pool = client->allocate("scene", protocol::PoolKind::Data, 4);
  fake->fail_writes = protocol::Error{ErrorCode::PermissionDenied, "role 'node' may not write 'scene'"};
  try {
    client->write_element(pool, 0, pools::encode_floats(std::vector<float>(4, 1.0f)));
    FAIL() << "write accepted";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), ErrorCode::PermissionDenied);
    EXPECT_NE(std::string(e.what()).find("may not write 'scene'"), std::string::npos);
  }
}

TEST_F(ClientTest, StartupBurstEstimatesTheOffsetFromTheFastestPings) {
  EXPECT_EQ(fake->pings.load(), 8);
  const auto estimate = client->clock_estimate();
  EXPECT_EQ(estimate.samples, 8u);
  EXPECT_EQ(estimate.offset_ns, kServerAhead);
  EXPECT_EQ(estimate.rtt_ns, 200'000);
}

TEST(ClientClockTest, OnTheServersClockOnlyTheFirstBurstIsPinged) {
  for (const bool same_clock : {false, true}) {
    auto transport = std::make_unique<FakeTransport>();
    transport->same_clock = same_clock;
    auto* fake = transport.get();
    ClientOptions options;
    options.clock_interval = std::chrono::milliseconds(5);
    Client client(options, std::move(transport));
    EXPECT_EQ(client.clock_estimate().same_clock, same_clock);
    // Sixty intervals: a client on another clock has pinged again by then.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    if (same_clock) EXPECT_EQ(fake->pings.load(), 8) << "pinged a server on its own clock after the burst";
    else EXPECT_GT(fake->pings.load(), 8) << "stopped pinging a server on another clock";
  }
}

TEST_F(ClientTest, BarrierReturnsTheRelease) {
  const auto release = client->barrier("wall", 12, 5, 3, std::chrono::milliseconds(100));
  ASSERT_TRUE(release);
  EXPECT_EQ(release->frame, 12u);
  EXPECT_EQ(release->version, 5u);
}

TEST(TransportFactoryTest, UnknownTransportIsRefused) {
  EXPECT_THROW(make_transport("carrier-pigeon", {}), std::invalid_argument);
}

}  // namespace
}  // namespace aquapool::client
