// The relay between real clients and a real aquapoold. What a fault does is checked
// by what arrives and in which order — an update held by the relay reaches its
// subscriber after one committed later reaches a subscriber that bypasses it — and
// by the relay's counters, never by how long anything took.

#include "relay/relay.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <utility>

#include "client/client.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::relay {
namespace {

using namespace std::chrono_literals;
using test::eventually;

client::ClientOptions through(std::uint16_t port, const std::string& role) {
  auto o = test::client_options(port, role, "relay-test-" + role);
  o.clock_sync = false;  // pings would muddy the byte counts
  return o;
}

std::vector<std::byte> floats(float value, std::size_t n = 4) {
  std::vector<std::byte> bytes(n * sizeof(float));
  for (std::size_t i = 0; i < n; ++i) std::memcpy(bytes.data() + i * sizeof(float), &value, sizeof value);
  return bytes;
}

// Which subscriber saw which version, in the order the updates arrived.
class Arrivals {
 public:
  client::UpdateCallback recorder(const std::string& who) {
    return [this, who](const pools::Pool& state, const protocol::Update&) {
      std::lock_guard lock(mutex_);
      order_.emplace_back(who, state.version());
    };
  }
  bool saw(const std::string& who, std::uint64_t version) const { return position(who, version) != kNever; }
  // Where in the arrival order `who` first held `version` or a later one; kNever if not yet.
  std::size_t position(const std::string& who, std::uint64_t version) const {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < order_.size(); ++i) {
      if (order_[i].first == who && order_[i].second >= version) return i;
    }
    return kNever;
  }

  static constexpr std::size_t kNever = static_cast<std::size_t>(-1);

 private:
  mutable std::mutex mutex_;
  std::vector<std::pair<std::string, std::uint64_t>> order_;
};

class RelayIntegrationTest : public ::testing::Test {
 protected:
  // Subscribes "relayed" (through the relay) and "direct" (to the server) to a new
  // pool; then, under `faults`, commits `first` and, once the direct subscriber holds
  // it, `second`, and waits for both subscribers to hold both. Returns whether the
  // relayed subscriber got `first` only after the direct one had `second`.
  bool held_past_a_later_commit(const FaultState& faults, std::uint32_t elements, std::uint32_t element_size,
                                const std::vector<protocol::ElementRange>& first,
                                const std::vector<protocol::ElementRange>& second) {
    client::Client writer(through(server_.port(), "writer"));
    const auto pool = writer.allocate("held", protocol::PoolKind::Data, elements, element_size);
    Arrivals arrivals;
    client::Client relayed(through(relay_.port(), "node"));
    relayed.subscribe(relayed.attach("held"), arrivals.recorder("relayed"));
    client::Client direct(through(server_.port(), "node"));
    direct.subscribe(direct.attach("held"), arrivals.recorder("direct"));

    relay_.set_faults(faults);
    const auto v1 = writer.write(pool, first).version;
    EXPECT_TRUE(eventually("the direct subscriber holds the first commit", [&] { return arrivals.saw("direct", v1); }));
    const auto v2 = writer.write(pool, second).version;
    EXPECT_TRUE(eventually("both subscribers hold both commits",
                           [&] { return arrivals.saw("direct", v2) && arrivals.saw("relayed", v2); }));
    return arrivals.position("relayed", v1) > arrivals.position("direct", v2);
  }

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

// A delay of at least 750 ms, far longer than two commits on loopback take even on a
// loaded host.
TEST_F(RelayIntegrationTest, ADelayedUpdateArrivesAfterOneCommittedLaterOnAnUndelayedPath) {
  EXPECT_TRUE(held_past_a_later_commit({.delay = 1000ms, .jitter = 250ms}, 4, 16, {{0, 1, floats(1)}},
                                       {{1, 1, floats(2)}}));
}

// 40 kB at 20 kB/s takes the relay two seconds; the 400 bytes after it take the direct
// path next to none.
TEST_F(RelayIntegrationTest, AThrottledBigUpdateArrivesAfterASmallOneCommittedLaterOnAnUnthrottledPath) {
  EXPECT_TRUE(held_past_a_later_commit({.bandwidth_bytes_per_s = 20000}, 101, 400, {{0, 100, floats(3, 10000)}},
                                       {{100, 1, floats(4, 100)}}));
}

TEST_F(RelayIntegrationTest, ABlackholeHoldsBytesAndTheyFlowWhenItEnds) {
  client::Client writer(through(server_.port(), "writer"));
  const auto pool = writer.allocate("held", protocol::PoolKind::Data, 4, 16);
  std::atomic<std::uint64_t> relayed_version{0};
  std::atomic<std::uint64_t> direct_version{0};
  client::Client reader(through(relay_.port(), "node"));
  reader.subscribe(reader.attach("held"), [&](const pools::Pool& state, const protocol::Update&) { relayed_version = state.version(); });
  client::Client direct(through(server_.port(), "node"));
  direct.subscribe(direct.attach("held"), [&](const pools::Pool& state, const protocol::Update&) { direct_version = state.version(); });

  relay_.set_faults({.blackhole = true});
  const auto to_client = relay_.stats().bytes_to_client;
  writer.write_element(pool, 1, floats(1));
  // The update has reached the subscriber that bypasses the relay: the relayed one's
  // left the server as early.
  ASSERT_TRUE(eventually("the direct subscriber holds version 1", [&] { return direct_version.load() == 1u; }));
  EXPECT_EQ(relayed_version.load(), 0u) << "an update crossed the blackhole";
  EXPECT_EQ(relay_.stats().bytes_to_client, to_client) << "bytes crossed the blackhole";
  relay_.set_faults({});
  EXPECT_TRUE(eventually("the relayed subscriber holds version 1", [&] { return relayed_version.load() == 1u; }));
  EXPECT_TRUE(reader.connected()) << "a short blackhole must not cost the connection";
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
  EXPECT_TRUE(eventually("the writer reconnects", [&] { return reconnected.load() == 1; }));
  EXPECT_EQ(writer.write_element(pool, 0, floats(1)).version, 1u);
  EXPECT_EQ(relay_.stats().cuts, 1u);
  EXPECT_EQ(relay_.stats().connections, 2u);
}

TEST_F(RelayIntegrationTest, AScriptRunsItsStepsInOrderAndEnds) {
  relay_.run_script(parse_fault_script("0 blackhole on\n100 blackhole off\n100 delay 10\n200 clear\n", "t"));
  EXPECT_TRUE(eventually("the script ends", [&] { return !relay_.script_running(); }));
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
