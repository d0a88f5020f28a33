// The relay between real clients and a real aquapoold. Timing assertions are lower
// bounds only (a delay can make things slower, never faster), so a loaded machine
// cannot fail them.

#include "relay/relay.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <thread>

#include "client/client.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::relay {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

client::ClientOptions through(std::uint16_t port, const std::string& role) {
  client::ClientOptions o;
  o.port = port;
  o.role = role;
  o.client_name = "relay-test-" + role;
  o.request_timeout = 2000ms;
  o.clock_sync = false;  // pings would muddy the byte counts and timings
  return o;
}

std::vector<std::byte> floats(float value, std::size_t n = 4) {
  std::vector<std::byte> bytes(n * sizeof(float));
  for (std::size_t i = 0; i < n; ++i) std::memcpy(bytes.data() + i * sizeof(float), &value, sizeof value);
  return bytes;
}

template <typename F>
bool eventually(F done, std::chrono::milliseconds limit = 10s) {
  const auto deadline = Clock::now() + limit;
  while (!done()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

class RelayIntegrationTest : public ::testing::Test {
 protected:
  test::ServerProcess server_;
  Relay relay_{{.target_port = server_.port()}};
};

TEST_F(RelayIntegrationTest, ForwardsAWholeSessionBothWays) {
  client::Client writer(through(relay_.port(), "writer"));
  const auto pool = writer.allocate("relayed", protocol::PoolKind::Data, 4, 16);
  const auto ack = writer.write_element(pool, 2, floats(7));
  EXPECT_EQ(ack.version, 1u);
  const auto stats = relay_.stats();
  EXPECT_EQ(stats.connections, 1u);
  EXPECT_GT(stats.bytes_to_target, 0u);
  EXPECT_GT(stats.bytes_to_client, 0u);
}

TEST_F(RelayIntegrationTest, DelayHoldsEveryRoundTripAtLeastTwiceTheMinimumDelay) {
  client::Client writer(through(relay_.port(), "writer"));
  const auto pool = writer.allocate("delayed", protocol::PoolKind::Data, 4, 16);
  relay_.set_faults({.delay = 60ms, .jitter = 20ms});
  for (int i = 0; i < 5; ++i) {
    const auto start = Clock::now();
    writer.write_element(pool, 0, floats(static_cast<float>(i)));
    EXPECT_GE(Clock::now() - start, 2 * (60ms - 20ms));
  }
}

TEST_F(RelayIntegrationTest, ABlackholeHoldsBytesAndTheyFlowWhenItEnds) {
  client::Client writer(through(server_.port(), "writer"));
  const auto pool = writer.allocate("held", protocol::PoolKind::Data, 4, 16);
  std::atomic<std::uint64_t> seen{0};
  client::Client reader(through(relay_.port(), "node"));
  reader.subscribe(reader.attach("held"), [&](const pools::Pool& state, const protocol::Update&) { seen = state.version(); });

  relay_.set_faults({.blackhole = true});
  writer.write_element(pool, 1, floats(1));
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(seen.load(), 0u) << "an update crossed the blackhole";
  relay_.set_faults({});
  EXPECT_TRUE(eventually([&] { return seen.load() == 1u; }));
  EXPECT_TRUE(reader.connected()) << "a short blackhole must not cost the connection";
}

TEST_F(RelayIntegrationTest, ThrottleBoundsTheRateOfABigTransfer) {
  client::Client writer(through(relay_.port(), "writer"));
  const auto pool = writer.allocate("throttled", protocol::PoolKind::Data, 1, 40000);
  relay_.set_faults({.bandwidth_bytes_per_s = 100000});
  const auto start = Clock::now();
  writer.write_element(pool, 0, floats(3, 10000));  // 40 kB up at 100 kB/s: at least 0.4 s
  EXPECT_GE(Clock::now() - start, 380ms);
}

TEST_F(RelayIntegrationTest, CutResetsEveryConnectionAndClientsReconnect) {
  std::atomic<int> reconnected{0};
  auto options = through(relay_.port(), "writer");
  options.on_connection = [&](const client::ConnectionEvent& e) {
    if (e.state == client::ConnectionState::Connected && e.reconnected) ++reconnected;
  };
  client::Client writer(options);
  const auto pool = writer.allocate("cut", protocol::PoolKind::Data, 4, 16);
  relay_.cut();
  EXPECT_TRUE(eventually([&] { return reconnected.load() == 1; }));
  EXPECT_EQ(writer.write_element(pool, 0, floats(1)).version, 1u);
  EXPECT_EQ(relay_.stats().cuts, 1u);
  EXPECT_EQ(relay_.stats().connections, 2u);
}

TEST_F(RelayIntegrationTest, AScriptRunsItsStepsInOrderAndEnds) {
  relay_.run_script(parse_fault_script("0 blackhole on\n100 blackhole off\n100 delay 10\n200 clear\n", "t"));
  EXPECT_TRUE(eventually([&] { return !relay_.script_running(); }));
  EXPECT_EQ(relay_.stats().script_steps, 4u);
  EXPECT_EQ(relay_.faults(), FaultState{});
}

TEST(RelayTest, AnAddressItCannotBindIsNamed) {
  try {
    Relay relay({.listen_address = "192.0.2.1", .target_port = 9});
    FAIL() << "bound a TEST-NET address";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("relay cannot listen on 192.0.2.1:0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aquapool::relay
