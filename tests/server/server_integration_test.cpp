// aquapoold as a real process on 127.0.0.1, spoken to in raw protocol. Timeouts here
// are hang guards; nothing depends on how fast the machine is.

#include <atomic>
#include <fstream>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "protocol/auth_proof.hpp"
#include "tests/server/raw_client.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::test {
namespace {

using namespace std::chrono_literals;

using protocol::ErrorCode;
using protocol::ErrorMessage;

constexpr const char* kToken = "s3cret";

ErrorCode error_code(const protocol::Message& message) {
  const auto* error = std::get_if<ErrorMessage>(&message);
  return error == nullptr ? ErrorCode::Internal : error->code;
}

std::string error_text(const protocol::Message& message) {
  const auto* error = std::get_if<ErrorMessage>(&message);
  return error == nullptr ? "(not an error)" : error->message;
}

// Resident memory of a process in MiB, from /proc/PID/status.
long rss_mib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kib = 0;
      status >> kib;
      return kib / 1024;
    }
  }
  return -1;
}

protocol::PoolInfo allocate(RawClient& client, const std::string& name, std::uint32_t count, std::uint32_t size) {
  const auto reply = client.call(protocol::Allocate{name, protocol::PoolKind::Data, count, size});
  if (!std::holds_alternative<protocol::PoolInfo>(reply)) throw std::runtime_error("allocate: " + error_text(reply));
  return std::get<protocol::PoolInfo>(reply);
}

protocol::WriteBatch batch(std::uint32_t pool_id, std::uint32_t first, std::uint32_t size, std::byte value) {
  return {pool_id, 0, {{first, 1, protocol::Bytes(size, value)}}};
}

TEST(ServerIntegrationTest, HandshakeWithTheRightTokenIsWelcomed) {
  ServerProcess server({.token = kToken});
  RawClient client(server.port());
  const auto challenge = client.read_challenge();
  EXPECT_EQ(challenge.server_name, "aquapoold");
  const auto handshake = client.make_handshake(challenge, kToken, "node-1", "node");
  client.send(1, handshake);
  const auto reply = client.receive();
  EXPECT_EQ(reply.request_id, 1u);
  const auto& welcome = std::get<protocol::Welcome>(reply.message);
  EXPECT_GT(welcome.session_id, 0u);
  // The server proves that it holds the token too.
  EXPECT_EQ(welcome.server_proof, protocol::server_proof(kToken, handshake.client_nonce, challenge.server_nonce));
}

TEST(ServerIntegrationTest, AWrongTokenIsRefusedBeforeAnyPoolOperation) {
  ServerProcess server({.token = kToken});
  RawClient client(server.port());
  const auto reply = client.handshake("guess", "intruder", "admin");
  EXPECT_EQ(error_code(reply), ErrorCode::AuthFailed);
  client.send(2, protocol::ListPools{});
  EXPECT_TRUE(client.wait_closed());
  auto observer = connect_as(server.port(), kToken, "node", "observer");
  EXPECT_EQ(server_stat(*observer, "aquapool_auth_failures_total"), 1u);
}

TEST(ServerIntegrationTest, AnUnknownRoleIsRefusedNamingIt) {
  ServerProcess server({.token = kToken});
  RawClient client(server.port());
  const auto reply = client.handshake(kToken, "c", "pilot");
  EXPECT_EQ(error_code(reply), ErrorCode::AuthFailed);
  EXPECT_NE(error_text(reply).find("'pilot'"), std::string::npos) << error_text(reply);
  EXPECT_TRUE(client.wait_closed());
}

TEST(ServerIntegrationTest, AHandshakeReplayedOnAnotherConnectionIsRefused) {
  ServerProcess server({.token = kToken});
  RawClient first(server.port());
  const auto recorded = first.make_handshake(first.read_challenge(), kToken, "node-1", "node");
  first.send(1, recorded);
  ASSERT_TRUE(std::holds_alternative<protocol::Welcome>(first.receive().message));

  RawClient replay(server.port());
  replay.read_challenge();  // a different nonce, which the recorded proof does not cover
  replay.send(1, recorded);
  EXPECT_EQ(error_code(replay.receive().message), ErrorCode::AuthFailed);
  EXPECT_TRUE(replay.wait_closed());
}

TEST(ServerIntegrationTest, AMessageBeforeTheHandshakeIsNotAuthenticated) {
  ServerProcess server;
  RawClient client(server.port());
  client.read_challenge();
  client.send(42, protocol::Attach{"scene"});
  const auto reply = client.receive();
  EXPECT_EQ(reply.request_id, 42u);
  EXPECT_EQ(error_code(reply.message), ErrorCode::NotAuthenticated);
  EXPECT_TRUE(client.wait_closed());
}

TEST(ServerIntegrationTest, GarbageClosesThatConnectionAndOthersAreStillServed) {
  ServerProcess server;
  auto good = connect_as(server.port(), "", "writer");
  RawClient bad(server.port());
  bad.read_challenge();
  const std::string noise = "GET / HTTP/1.1\r\nHost: aquapool\r\n\r\n";
  bad.send_raw(std::as_bytes(std::span(noise.data(), noise.size())));
  const auto reply = bad.receive();
  EXPECT_EQ(reply.request_id, 0u);
  EXPECT_EQ(error_code(reply.message), ErrorCode::BadMagic);
  EXPECT_TRUE(bad.wait_closed());

  EXPECT_TRUE(std::holds_alternative<protocol::PoolList>(good->call(protocol::ListPools{})));
  EXPECT_TRUE(server.running());
}

TEST(ServerIntegrationTest, AnOversizedLengthIsRefusedWithoutAllocating) {
  ServerProcess server;
  auto client = connect_as(server.port(), "", "writer");
  const long rss_before = rss_mib(server.pid());
  // A header announcing a payload of almost 4 GiB, and nothing after it.
  auto header = protocol::encode(protocol::Envelope{7, protocol::ListPools{}});
  for (std::size_t i = 12; i < 16; ++i) header[i] = std::byte{0xff};
  client->send_raw(header);
  const auto reply = client->receive();
  EXPECT_EQ(reply.request_id, 7u);
  EXPECT_EQ(error_code(reply.message), ErrorCode::MessageTooLarge);
  EXPECT_NE(error_text(reply.message).find("exceeds the limit of 1048576"), std::string::npos);
  EXPECT_TRUE(client->wait_closed());
  EXPECT_LT(rss_mib(server.pid()), rss_before + 16);
}

TEST(ServerIntegrationTest, TheNodeRoleCannotWriteAndThePoolStaysUnchanged) {
  ServerProcess server({.config_json = R"({"pools": [{"name": "scene", "kind": "data", "element_count": 4}]})"});
  auto node = connect_as(server.port(), "", "node");
  const auto info = std::get<protocol::PoolInfo>(node->call(protocol::Attach{"scene"}));
  const auto denied = node->call(batch(info.pool_id, 0, info.element_size, std::byte{1}));
  EXPECT_EQ(error_code(denied), ErrorCode::PermissionDenied);
  EXPECT_EQ(error_text(denied), "role 'node' may not write pool 'scene'");
  EXPECT_EQ(error_code(node->call(protocol::Allocate{"mine", protocol::PoolKind::Data, 1, 0})),
            ErrorCode::PermissionDenied);
  // A semantic error leaves the connection open: the same node subscribes next.
  const auto snapshot = std::get<protocol::Snapshot>(node->call(protocol::Subscribe{info.pool_id}));
  EXPECT_EQ(snapshot.pool.version, 0u);
  EXPECT_EQ(snapshot.data, protocol::Bytes(4 * 64, std::byte{0}));
}

TEST(ServerIntegrationTest, ConfigRolesReplaceTheDefaults) {
  ServerProcess server({.config_json = R"({
      "pools": [{"name": "sensors.head", "kind": "sensor", "element_count": 1},
                {"name": "scene", "kind": "data", "element_count": 1}],
      "roles": {"tracker": {"read": ["sensors.*"], "write": ["sensors.*"]}}})"});
  auto tracker = connect_as(server.port(), "", "tracker");
  const auto list = std::get<protocol::PoolList>(tracker->call(protocol::ListPools{}));
  ASSERT_EQ(list.pools.size(), 1u);  // only what it may read
  EXPECT_EQ(list.pools[0].name, "sensors.head");
  EXPECT_EQ(error_code(tracker->call(protocol::Attach{"scene"})), ErrorCode::PermissionDenied);
  const auto ack = tracker->call(batch(list.pools[0].pool_id, 0, list.pools[0].element_size, std::byte{3}));
  EXPECT_EQ(std::get<protocol::WriteAck>(ack).version, 1u);

  RawClient node(server.port());
  EXPECT_EQ(error_code(node.handshake("", "n", "node")), ErrorCode::AuthFailed);
}

TEST(ServerIntegrationTest, SemanticErrorsAreRepliedAndTheConnectionStays) {
  ServerProcess server;
  auto writer = connect_as(server.port(), "", "writer");
  EXPECT_EQ(error_code(writer->call(protocol::Attach{"nothing"})), ErrorCode::UnknownPool);
  EXPECT_EQ(error_code(writer->call(protocol::Subscribe{77})), ErrorCode::UnknownPool);
  const auto info = allocate(*writer, "scene", 4, 16);
  EXPECT_EQ(allocate(*writer, "scene", 4, 16).pool_id, info.pool_id);
  EXPECT_EQ(error_code(writer->call(protocol::Allocate{"scene", protocol::PoolKind::Data, 5, 16})),
            ErrorCode::PoolExists);
  EXPECT_EQ(error_code(writer->call(batch(info.pool_id, 4, 16, std::byte{1}))), ErrorCode::IndexOutOfRange);
  EXPECT_EQ(error_code(writer->call(batch(info.pool_id, 0, 15, std::byte{1}))), ErrorCode::WrongElementSize);
  EXPECT_EQ(error_code(writer->call(protocol::Welcome{})), ErrorCode::UnexpectedMessage);
  EXPECT_EQ(error_code(writer->call(protocol::BarrierArrive{"g", 1, 0, 0})), ErrorCode::InvalidArgument);
  EXPECT_EQ(std::get<protocol::WriteAck>(writer->call(batch(info.pool_id, 0, 16, std::byte{1}))).version, 1u);
}

TEST(ServerIntegrationTest, AClientThatHalfClosesStillGetsItsReplies) {
  ServerProcess server;
  auto writer = connect_as(server.port(), "", "writer");
  writer->send(5, protocol::Allocate{"scene", protocol::PoolKind::Data, 2, 0});
  writer->send(6, protocol::ListPools{});
  writer->shutdown_send();
  EXPECT_EQ(writer->receive().request_id, 5u);
  EXPECT_EQ(std::get<protocol::PoolList>(writer->receive().message).pools.size(), 1u);
  EXPECT_TRUE(writer->wait_closed());
}

TEST(ServerIntegrationTest, ByeClosesAfterWhatIsQueued) {
  ServerProcess server;
  auto client = connect_as(server.port(), "", "node");
  client->send(1, protocol::ClockPing{1});
  client->send(2, protocol::Bye{});
  EXPECT_EQ(client->receive().request_id, 1u);
  EXPECT_TRUE(client->wait_closed());
}

TEST(ServerIntegrationTest, SubscribeGivesASnapshotThenUpdatesWithIncreasingVersions) {
  ServerProcess server;
  auto writer = connect_as(server.port(), "", "writer");
  const auto info = allocate(*writer, "scene", 8, 16);
  writer->call(batch(info.pool_id, 1, 16, std::byte{9}));

  auto node = connect_as(server.port(), "", "node");
  const auto snapshot = std::get<protocol::Snapshot>(node->call(protocol::Subscribe{info.pool_id}));
  EXPECT_EQ(snapshot.pool.version, 1u);
  EXPECT_EQ(snapshot.data[16], std::byte{9});

  for (std::uint8_t i = 0; i < 5; ++i) {
    const auto ack = std::get<protocol::WriteAck>(writer->call(batch(info.pool_id, i, 16, std::byte{i})));
    EXPECT_EQ(ack.version, 2u + i);
  }
  std::uint64_t last = snapshot.pool.version;
  while (last < 6) {
    const auto envelope = node->receive();
    EXPECT_EQ(envelope.request_id, 0u);
    const auto& update = std::get<protocol::Update>(envelope.message);
    EXPECT_GT(update.version, last);
    EXPECT_EQ(update.version - last, update.commits);
    for (const auto& r : update.ranges) EXPECT_EQ(r.bytes.size(), r.count * 16u);  // changed elements only
    last = update.version;
  }
  EXPECT_EQ(last, 6u);

  // After Unsubscribe no more updates come: the next message is the ClockPong.
  EXPECT_TRUE(std::holds_alternative<protocol::Ack>(node->call(protocol::Unsubscribe{info.pool_id})));
  writer->call(batch(info.pool_id, 0, 16, std::byte{1}));
  node->send(99, protocol::ClockPing{5});
  const auto pong = node->receive();
  EXPECT_EQ(pong.request_id, 99u);
  const auto& times = std::get<protocol::ClockPong>(pong.message);
  EXPECT_EQ(times.t1, 5);
  EXPECT_LE(times.t2, times.t3);
}

// The ack goes out before the fan-out to others, but a writer subscribed to its
// own pool still reads its update first, then the ack: it never sees an ack for a
// version its replica does not hold yet.
TEST(ServerIntegrationTest, AWriterSubscribedToItsOwnPoolGetsItsUpdateBeforeTheAck) {
  ServerProcess server;
  auto writer = connect_as(server.port(), "", "writer");
  const auto info = allocate(*writer, "scene", 8, 16);
  ASSERT_TRUE(std::holds_alternative<protocol::Snapshot>(writer->call(protocol::Subscribe{info.pool_id})));
  auto node = connect_as(server.port(), "", "node");
  ASSERT_TRUE(std::holds_alternative<protocol::Snapshot>(node->call(protocol::Subscribe{info.pool_id})));

  for (std::uint32_t i = 1; i <= 20; ++i) {
    writer->send(100 + i, batch(info.pool_id, i % 8, 16, static_cast<std::byte>(i)));
    const auto update = writer->receive();
    EXPECT_EQ(update.request_id, 0u);
    EXPECT_EQ(std::get<protocol::Update>(update.message).version, i);
    const auto ack = writer->receive();
    EXPECT_EQ(ack.request_id, 100 + i);
    EXPECT_EQ(std::get<protocol::WriteAck>(ack.message).version, i);
  }
  std::uint64_t last = 0;
  while (last < 20) last = std::get<protocol::Update>(node->receive().message).version;
  EXPECT_EQ(last, 20u);
}

TEST(ServerIntegrationTest, ASubscriberThatStopsReadingDelaysNobody) {
  ServerProcess server({.extra_args = {"--write-timeout-ms", "1000"}});
  constexpr std::uint32_t kElementSize = 10 * 1024;
  constexpr std::uint32_t kCommits = 2000;
  auto writer = connect_as(server.port(), "", "writer", "writer");
  const auto info = allocate(*writer, "bulk", 64, kElementSize);

  auto stuck = connect_as(server.port(), "", "node", "stuck", 4096);
  stuck->send(1, protocol::Subscribe{info.pool_id});  // and never reads again
  auto fast = connect_as(server.port(), "", "node", "fast");
  ASSERT_TRUE(std::holds_alternative<protocol::Snapshot>(fast->call(protocol::Subscribe{info.pool_id})));

  std::atomic<std::uint64_t> fast_version{0};
  std::thread reader([&] {
    try {
      while (fast_version < kCommits) {
        const auto envelope = fast->receive(60s);
        if (const auto* u = std::get_if<protocol::Update>(&envelope.message)) fast_version = u->version;
      }
    } catch (const std::exception&) {
      // Leaves fast_version short of kCommits, which the test reports.
    }
  });
  long peak_rss = 0;
  for (std::uint32_t i = 0; i < kCommits; ++i) {
    writer->call(batch(info.pool_id, i % 64, kElementSize, static_cast<std::byte>(i)));
    if (i % 100 == 0) peak_rss = std::max(peak_rss, rss_mib(server.pid()));
  }
  reader.join();
  EXPECT_EQ(fast_version, kCommits);
  EXPECT_LT(peak_rss, 200) << "server RSS grew with the stuck subscriber";

  // The stuck subscriber was either cut off by the write timeout or, if it is still
  // there, gets the latest state coalesced rather than 2000 queued updates.
  bool disconnected = false;
  std::uint64_t stuck_version = 0;
  std::uint32_t updates = 0;
  try {
    while (stuck_version < kCommits) {
      const auto envelope = stuck->receive(5s);
      if (const auto* u = std::get_if<protocol::Update>(&envelope.message)) {
        stuck_version = u->version;
        ++updates;
      }
    }
  } catch (const std::runtime_error&) {
    disconnected = true;
  }
  if (disconnected) {
    EXPECT_EQ(server_stat(*writer, "aquapool_slow_disconnects_total"), 1u);
  } else {
    EXPECT_LT(updates, kCommits);
  }
}

// A subscriber that does not read: the first sends go straight into its socket,
// then one is cut short and its rest waits for the socket while later commits
// coalesce. Once it reads, the stream is well framed, the versions rise and it ends
// at the last commit's values.
TEST(ServerIntegrationTest, AShortWriteFinishesLaterAndTheCommitsBehindItCoalesce) {
  ServerProcess server;
  constexpr std::uint32_t kElements = 64;
  constexpr std::uint32_t kElementSize = 8 * 1024;  // 512 KiB per commit of the whole pool
  constexpr std::uint32_t kCommits = 40;            // far more than two socket buffers
  auto writer = connect_as(server.port(), "", "writer", "writer");
  const auto info = allocate(*writer, "bulk", kElements, kElementSize);
  auto slow = connect_as(server.port(), "", "node", "slow", 4096);
  ASSERT_TRUE(std::holds_alternative<protocol::Snapshot>(slow->call(protocol::Subscribe{info.pool_id})));

  for (std::uint32_t i = 1; i <= kCommits; ++i) {
    const protocol::WriteBatch whole{
        info.pool_id, 0, {{0, kElements, protocol::Bytes(std::size_t{kElements} * kElementSize, std::byte(i))}}};
    ASSERT_TRUE(std::holds_alternative<protocol::WriteAck>(writer->call(whole)));
  }
  std::uint64_t version = 0;
  std::uint32_t updates = 0;
  while (version < kCommits) {
    const auto update = slow->receive_as<protocol::Update>();
    EXPECT_GT(update.version, version);
    version = update.version;
    ++updates;
    if (version == kCommits) {
      ASSERT_EQ(update.ranges.size(), 1u);
      EXPECT_EQ(update.ranges[0].bytes.back(), std::byte(kCommits));
    }
  }
  EXPECT_LT(updates, kCommits);
  EXPECT_GE(server_stat(*writer, "aquapool_updates_coalesced_total"), 1u);
}

TEST(ServerIntegrationTest, AStuckSubscriberIsDisconnectedByTheWriteTimeout) {
  ServerProcess server({.extra_args = {"--write-timeout-ms", "200"}});
  constexpr std::uint32_t kElementSize = 10 * 1024;
  auto writer = connect_as(server.port(), "", "writer", "writer");
  const auto info = allocate(*writer, "bulk", 64, kElementSize);
  auto stuck = connect_as(server.port(), "", "node", "stuck", 4096);
  stuck->send(1, protocol::Subscribe{info.pool_id});

  // Commit until the server gives up on the stuck subscriber.
  std::uint32_t commits = 0;
  ASSERT_TRUE(eventually("the write timeout to disconnect a subscriber", [&] {
    writer->call(batch(info.pool_id, commits % 64, kElementSize, static_cast<std::byte>(commits)));
    ++commits;
    return server_stat(*writer, "aquapool_slow_disconnects_total") == 1;
  }, {.time = 60s, .interval = 0ms}));
  EXPECT_TRUE(stuck->wait_closed()) << "another connection than the stuck one was closed";
  // The writer is unaffected.
  EXPECT_TRUE(std::holds_alternative<protocol::WriteAck>(writer->call(batch(info.pool_id, 0, kElementSize, std::byte{1}))));
}

TEST(ServerIntegrationTest, AClientThatNeverReadsItsRepliesCannotGrowTheServer) {
  ServerProcess server({.extra_args = {"--write-timeout-ms", "200"}});
  auto writer = connect_as(server.port(), "", "writer", "writer");
  const auto info = allocate(*writer, "bulk", 64, 10 * 1024);  // 640 KiB snapshots
  auto greedy = connect_as(server.port(), "", "node", "greedy", 4096);
  // 400 subscribes would queue 250 MiB of snapshots if the server kept reading.
  std::thread sender([&] {
    try {
      for (std::uint32_t i = 0; i < 400; ++i) greedy->send(i + 10, protocol::Subscribe{info.pool_id});
    } catch (const std::runtime_error&) {
      // The server closed the connection: the point of the test.
    }
  });
  long peak_rss = 0;
  EXPECT_TRUE(eventually("the write timeout to disconnect the greedy client", [&] {
    peak_rss = std::max(peak_rss, rss_mib(server.pid()));
    return server_stat(*writer, "aquapool_slow_disconnects_total") == 1;
  }, {.time = 60s, .interval = 10ms}));
  sender.join();
  EXPECT_LT(peak_rss, 200);
  EXPECT_TRUE(std::holds_alternative<protocol::PoolList>(writer->call(protocol::ListPools{})));
}

TEST(ServerIntegrationTest, BarrierReleasesEveryMemberWithTheCommonVersion) {
  ServerProcess server;
  auto a = connect_as(server.port(), "", "node", "a");
  auto b = connect_as(server.port(), "", "node", "b");
  a->send(1, protocol::BarrierArrive{"wall", 3, 12, 2});
  b->send(1, protocol::BarrierArrive{"wall", 3, 10, 2});
  for (auto* client : {a.get(), b.get()}) {
    const auto envelope = client->receive();
    EXPECT_EQ(envelope.request_id, 0u);
    const auto& release = std::get<protocol::BarrierRelease>(envelope.message);
    EXPECT_EQ(release.group, "wall");
    EXPECT_EQ(release.frame, 3u);
    EXPECT_EQ(release.version, 10u);
    EXPECT_EQ(release.members, 2u);
  }
  // b leaves while a waits for frame 4: a is released without it.
  a->send(2, protocol::BarrierArrive{"wall", 4, 12, 2});
  b.reset();
  const auto release = a->receive_as<protocol::BarrierRelease>();
  EXPECT_EQ(release.frame, 4u);
  EXPECT_EQ(release.members, 1u);
}

TEST(ServerIntegrationTest, ASilentClientIsClosedByTheTimeouts) {
  ServerProcess server({.extra_args = {"--handshake-timeout-ms", "200", "--idle-timeout-ms", "300"}});
  RawClient unauthenticated(server.port());
  unauthenticated.read_challenge();
  EXPECT_EQ(error_code(unauthenticated.receive().message), ErrorCode::Timeout);
  EXPECT_TRUE(unauthenticated.wait_closed());

  auto idle = connect_as(server.port(), "", "node");
  const auto reply = idle->receive();
  EXPECT_EQ(error_code(reply.message), ErrorCode::Timeout);
  EXPECT_EQ(error_text(reply.message), "no bytes from the client for 300 ms");
  EXPECT_TRUE(idle->wait_closed());
}

TEST(ServerIntegrationTest, ConnectionsBeyondTheLimitAreRefused) {
  ServerProcess server({.extra_args = {"--max-connections", "1"}});
  auto first = connect_as(server.port(), "", "node");
  RawClient second(server.port());
  EXPECT_EQ(error_code(second.receive().message), ErrorCode::LimitExceeded);
  EXPECT_TRUE(second.wait_closed());
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++count;
  return count;
}

TEST(ServerIntegrationTest, AFloodOfRefusedConnectionsIsCountedNotLoggedLineByLine) {
  ServerProcess server({.extra_args = {"--max-connections", "1"}});
  auto first = connect_as(server.port(), "", "node");
  constexpr int kFlood = 40;
  const auto started = std::chrono::steady_clock::now();
  for (int i = 0; i < kFlood; ++i) {
    RawClient refused(server.port());
    ASSERT_EQ(error_code(refused.receive().message), ErrorCode::LimitExceeded) << "connection " << i;
    EXPECT_TRUE(refused.wait_closed());
  }
  const auto seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(server.stop(), 0);
  const auto log = server.log();
  // Every refusal is counted. The log says the first at once, then at most one line a
  // second: the bound follows the time the flood took, however fast or slow it went.
  EXPECT_NE(log.find("connections_refused=" + std::to_string(kFlood)), std::string::npos) << log;
  EXPECT_EQ(log.find("refused "), log.find("refused a connection: ")) << log;
  EXPECT_LE(count_of(log, "refused "), 1 + static_cast<std::size_t>(std::ceil(seconds))) << log;
}

TEST(ServerIntegrationTest, SigtermStopsCleanlyWithExitZero) {
  ServerProcess server;
  auto client = connect_as(server.port(), "", "writer");
  allocate(*client, "scene", 1, 4);
  EXPECT_EQ(server.stop(), 0);
  EXPECT_TRUE(client->wait_closed());
  // Its last words: no one is left to ask for the counters.
  EXPECT_NE(server.log().find("stopped: connections=1"), std::string::npos) << server.log();
}

TEST(ServerIntegrationTest, RestartServesOnTheSamePort) {
  ServerProcess server;
  const auto port = server.port();
  server.restart();
  EXPECT_EQ(server.port(), port);
  EXPECT_NO_THROW(connect_as(server.port(), "", "node"));
}

TEST(ServerIntegrationTest, StartupErrorsAreReportedAndExitNonZero) {
  const auto directory = std::filesystem::temp_directory_path() / ("aquapoold-startup-" + std::to_string(::getpid()));
  std::filesystem::create_directories(directory);
  const auto config = directory / "config.json";
  std::ofstream(config) << R"({"pools": [{"name": "p", "kind": "projektor", "element_count": 1}]})";
  const auto empty_token = directory / "token";
  std::ofstream(empty_token) << "\n";

  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"--port", "0", "--config", config.string()},
       R"(pools[0].kind: "projektor" is not one of projector, pipe, sensor, data)"},
      {{"--port", "0", "--listen", "0.0.0.0"}, "refusing to listen on 0.0.0.0 without a token"},
      {{"--port", "0", "--token-file", empty_token.string()}, "token file " + empty_token.string() + " is empty"},
      {{"--port", "0", "--token-file", (directory / "missing").string()}, "cannot be opened"},
  };
  for (const auto& c : cases) {
    const auto result = run_aquapoold(c.args);
    EXPECT_NE(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find(c.message), std::string::npos) << result.output;
  }
  std::filesystem::remove_all(directory);
}

}  // namespace
}  // namespace aquapool::test
