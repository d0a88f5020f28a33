// The client library's transport-neutral promises, run once per transport: "tcp"
// against a real aquapoold child process on 127.0.0.1, "dds" with no server at all
// (Cyclone DDS on loopback, each test process in a DDS domain of its own). Fan-out
// to subscribers, whole commits only, late joiners, clear errors, the clock and the
// swap barrier. Timeouts are hang guards only.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <optional>
#include <thread>

#include <unistd.h>

#include "client/client.hpp"
#include "pools/elements.hpp"
#include "tests/integration/commit_observer.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::client {
namespace {

using namespace std::chrono_literals;
using protocol::ErrorCode;
using protocol::PoolKind;
using protocol::ProtocolError;
using namespace test_support;

const std::string kConfig = R"({
  "roles": {"writer": {"read": ["*"], "write": ["*"], "allocate": true}, "node": {"read": ["*"]}}
})";

class ClientTransportIntegrationTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    // A barrier that timed out would release early; the hang guard is the limit here.
    if (GetParam() == "tcp") server.emplace(test::ServerProcessOptions{.config_json = kConfig, .extra_args = {"--barrier-timeout", "30000"}});
  }

  ClientOptions options_for(const std::string& name, const std::string& role) const {
    auto options = server ? test::client_options(server->port(), role, name) : test::dds_client_options(role, name);
    // A replay deep enough that an unpaced writer of these few commits never forces a re-read.
    options.dds_history_depth = 128;
    return options;
  }

  // Pool names with the pid: over DDS a domain is a network, not a process.
  static std::string pool_name(const std::string& stem) { return "transport-test." + stem + "." + std::to_string(getpid()); }

  std::optional<test::ServerProcess> server;
};

TEST_P(ClientTransportIntegrationTest, SubscribersAllEndAtTheFinalStateAndNeverSeeHalfACommit) {
  constexpr int kSubscribers = 10;
  constexpr int kCommits = 150;
  Client writer(options_for("writer", "writer"));
  const auto scene = writer.allocate(pool_name("scene"), PoolKind::Data, kElements, kFloats * 4);

  std::vector<std::unique_ptr<Client>> subscribers;
  std::vector<std::unique_ptr<Observed>> observed;
  for (int i = 0; i < kSubscribers; ++i) {
    subscribers.push_back(std::make_unique<Client>(options_for("node-" + std::to_string(i), "node")));
    observed.push_back(std::make_unique<Observed>());
    subscribers.back()->subscribe(subscribers.back()->attach(scene.name()), observed.back()->callback());
  }

  // A render-thread style reader polls its replica without locks meanwhile.
  std::atomic<bool> writing{true};
  std::atomic<std::size_t> torn_reads{0}, reads{0};
  std::thread reader_thread([&] {
    auto reader = subscribers.front()->reader(subscribers.front()->attach(scene.name()));
    std::uint64_t last = 0;
    while (writing.load()) {
      const auto& now = reader.acquire();
      if (std::isnan(uniform_value(now)) || now.version() < last) ++torn_reads;
      last = now.version();
      ++reads;
      std::this_thread::sleep_for(100us);
    }
  });

  std::uint64_t final_version = 0;
  for (int i = 1; i <= kCommits; ++i) final_version = writer.write(scene, uniform_batch(static_cast<float>(i))).version;
  EXPECT_EQ(final_version, static_cast<std::uint64_t>(kCommits)) << "a fresh pool's commits are numbered 1, 2, ...";

  for (int i = 0; i < kSubscribers; ++i) {
    auto& seen = *observed[static_cast<std::size_t>(i)];
    ASSERT_TRUE(seen.wait_for_version(final_version)) << "subscriber " << i << " never reached version " << final_version;
    std::lock_guard lock(seen.mutex);
    EXPECT_EQ(seen.versions.back(), final_version) << "subscriber " << i;
    EXPECT_EQ(seen.last_value, static_cast<float>(kCommits)) << "subscriber " << i;
    EXPECT_EQ(seen.torn, 0u) << "subscriber " << i << " saw half a commit";
    EXPECT_EQ(seen.backwards, 0u) << "subscriber " << i << " saw a version go backwards";
  }
  writing.store(false);
  reader_thread.join();
  EXPECT_EQ(torn_reads.load(), 0u);
  EXPECT_GT(reads.load(), 0u);
}

TEST_P(ClientTransportIntegrationTest, LateJoinerGetsTheSnapshotThenEveryLaterVersion) {
  Client writer(options_for("writer", "writer"));
  const auto scene = writer.allocate(pool_name("scene"), PoolKind::Data, kElements, kFloats * 4);
  for (int i = 1; i <= 40; ++i) writer.write(scene, uniform_batch(static_cast<float>(i)));

  Client late(options_for("late", "node"));
  Observed seen;
  const auto attached = late.attach(scene.name());
  EXPECT_EQ(attached.element_count(), kElements);
  EXPECT_EQ(attached.element_size(), kFloats * 4);
  late.subscribe(attached, seen.callback());
  {
    auto reader = late.reader(attached);
    EXPECT_EQ(reader.acquire().version(), 40u);  // the snapshot is in before subscribe returns
    EXPECT_EQ(uniform_value(reader.acquire()), 40.0f);
  }
  std::uint64_t final_version = 0;
  for (int i = 41; i <= 80; ++i) final_version = writer.write(scene, uniform_batch(static_cast<float>(i))).version;
  ASSERT_TRUE(seen.wait_for_version(final_version));

  std::lock_guard lock(seen.mutex);
  ASSERT_FALSE(seen.versions.empty());
  EXPECT_EQ(seen.commits.front(), 0u);  // the snapshot
  EXPECT_EQ(seen.versions.front(), 40u);
  for (std::size_t i = 1; i < seen.versions.size(); ++i) {
    // Coalesced updates may skip versions, but only by the commits they cover.
    EXPECT_EQ(seen.versions[i] - seen.versions[i - 1], seen.commits[i]) << "update " << i;
  }
  EXPECT_EQ(seen.versions.back(), final_version);
  EXPECT_EQ(seen.last_value, 80.0f);
  EXPECT_EQ(seen.torn, 0u);
}

// The code and message a call failed with; Internal and "(nothing thrown)" when it
// did not fail, which no expectation below accepts.
struct Failure {
  ErrorCode code = ErrorCode::Internal;
  std::string message = "(nothing thrown)";
};

Failure failure_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const ProtocolError& e) {
    return {e.code(), e.what()};
  }
  return {};
}

TEST_P(ClientTransportIntegrationTest, BadRequestsFailWithTheirCodeAndChangeNothing) {
  Client writer(options_for("writer", "writer"));
  const auto scene = writer.allocate(pool_name("scene"), PoolKind::Data, kElements, kFloats * 4);
  writer.write(scene, uniform_batch(7.0f));
  const std::vector<float> one(kFloats, 9.0f);
  const std::vector<float> too_short(kFloats - 1, 9.0f);

  const std::string missing = pool_name("missing");
  const auto unknown = failure_of([&] { writer.attach(missing); });
  EXPECT_EQ(unknown.code, ErrorCode::UnknownPool);
  EXPECT_NE(unknown.message.find(missing), std::string::npos) << unknown.message;
  EXPECT_EQ(failure_of([&] { writer.write_element(scene, kElements, pools::encode_floats(one)); }).code,
            ErrorCode::IndexOutOfRange);
  EXPECT_EQ(failure_of([&] { writer.write_element(scene, 0, pools::encode_floats(too_short)); }).code,
            ErrorCode::WrongElementSize);
  EXPECT_EQ(failure_of([&] { writer.allocate("", PoolKind::Data, 1, 4); }).code, ErrorCode::InvalidArgument);
  // The same name with another shape is refused with one code on both transports,
  // naming the pool.
  const auto refused = failure_of([&] { writer.allocate(scene.name(), PoolKind::Data, kElements + 1, kFloats * 4); });
  EXPECT_EQ(refused.code, ErrorCode::PoolExists);
  EXPECT_NE(refused.message.find(scene.name()), std::string::npos) << refused.message;

  Client reader(options_for("reader", "node"));
  const auto viewed = reader.attach(scene.name());
  reader.subscribe(viewed);
  EXPECT_EQ(reader.reader(viewed).acquire().version(), 1u) << "a refused request committed something";
  EXPECT_EQ(uniform_value(reader.reader(viewed).acquire()), 7.0f);
}

// One host, one CLOCK_MONOTONIC: the pong says so, and the offset is exactly 0.
TEST_P(ClientTransportIntegrationTest, AServerOnThisHostIsKnownToBeOnTheSameClock) {
  auto options = options_for("clock", "node");
  options.clock_interval = std::chrono::hours(1);
  Client client(options);
  const auto estimate = client.clock_estimate();
  ASSERT_GT(estimate.samples, 0u);
  EXPECT_TRUE(estimate.same_clock);
  EXPECT_EQ(estimate.offset_ns, 0);
}

TEST_P(ClientTransportIntegrationTest, ClockOffsetEstimatedOnOneHostIsSmall) {
  auto options = options_for("clock", "node");
  options.clock_interval = std::chrono::hours(1);  // the constructor's burst only: the estimate holds still
  options.clock_mode = ClockMode::Estimate;  // as across hosts
  Client client(options);
  const auto estimate = client.clock_estimate();
  ASSERT_GT(estimate.samples, 0u);
  EXPECT_FALSE(estimate.same_clock);
  // One host, one CLOCK_MONOTONIC: the true offset is 0, and the fastest exchange
  // bounds the error by half its round trip. A wrong formula would be off by the
  // whole round trip or worse.
  EXPECT_GE(estimate.rtt_ns, 0);
  EXPECT_LE(std::abs(estimate.offset_ns), estimate.rtt_ns / 2 + 1) << "offset " << estimate.offset_ns << " ns";
  // server_now_ns() is this host's clock moved by the estimate.
  const auto local_ns = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  const auto before = local_ns();
  const auto server_now = client.server_now_ns();
  const auto after = local_ns();
  EXPECT_GE(server_now, before + estimate.offset_ns);
  EXPECT_LE(server_now, after + estimate.offset_ns);
}

TEST_P(ClientTransportIntegrationTest, BarrierReleasesAllMembersTogether) {
  constexpr std::uint32_t kMembers = 3;
  const std::string group = pool_name("wall");
  std::vector<std::thread> members;
  std::atomic<int> released{0};
  for (std::uint32_t m = 0; m < kMembers; ++m) {
    members.emplace_back([&, m] {
      Client client(options_for("member-" + std::to_string(m), "node"));
      const auto release = client.barrier(group, 1, 10 + m, kMembers, std::chrono::milliseconds(kHangGuard));
      if (release && release->frame == 1 && release->version == 10 && release->members == kMembers) ++released;
    });
  }
  for (auto& t : members) t.join();
  EXPECT_EQ(released.load(), static_cast<int>(kMembers));
}

std::string transport_name(const ::testing::TestParamInfo<std::string>& param) { return param.param; }

#if AQUAPOOL_WITH_DDS
INSTANTIATE_TEST_SUITE_P(Transports, ClientTransportIntegrationTest, ::testing::Values("tcp", "dds"),
                         transport_name);
#else
INSTANTIATE_TEST_SUITE_P(Transports, ClientTransportIntegrationTest, ::testing::Values("tcp"),
                         transport_name);
#endif

}  // namespace
}  // namespace aquapool::client
