// The client's behaviour over the DDS transport, between two real processes on
// loopback: the peer (dds_peer_main.cpp) writes commits whose floats all equal the
// commit's number, this process reads through client::Client. No aquapoold runs.
#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "client/client.hpp"
#include "pools/elements.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/process.hpp"

namespace aquapool::client {
namespace {

using namespace std::chrono_literals;

using test::eventually;

std::string unique_pool(const std::string& stem) { return "dds-test." + stem + "." + std::to_string(getpid()); }

// The writer peer (dds_peer_main.cpp), in this process's domain: it speaks on stdout
// and logs on stderr, and exits when its stdin closes.
class Peer : public test::Process {
 public:
  explicit Peer(std::vector<std::string> args)
      : Process({.argv = with_peer(std::move(args)), .split_stderr = true, .stdin_pipe = true}) {}
  // A clean exit, as a writer that is done: its participant says goodbye.
  ~Peer() {
    close_input();
    wait(5s);
  }
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;

 private:
  static std::vector<std::string> with_peer(std::vector<std::string> args) {
    args.insert(args.begin(), {AQUAPOOL_DDS_PEER, "--domain", std::to_string(test::test_dds_domain())});
    return args;
  }
};

ClientOptions dds_options() { return test::dds_client_options("node"); }

// Allocating and writing need a role that may (docs/DDS.md, "Rights").
ClientOptions writer_options() { return test::dds_client_options("writer"); }

// The one value every float of a whole commit holds, or nullopt for a mixed state.
std::optional<float> uniform_value(const pools::Pool& state) {
  std::vector<float> floats(state.data().size() / sizeof(float));
  std::memcpy(floats.data(), state.data().data(), state.data().size());
  for (const auto value : floats) {
    if (value != floats.front()) return std::nullopt;
  }
  return floats.front();
}

// KEEP_LAST lets a fast writer overwrite samples a reader has not taken yet; the
// transport then reads the pool afresh, so a subscriber may skip commits (as the TCP
// server coalesces them) but never sees half of one or an older one.
TEST(DdsTransportIntegrationTest, SubscriberSeesOnlyWholeCommitsInOrder) {
  const auto pool = unique_pool("live");
  constexpr int kCommits = 300;
  Peer peer({"--pool", pool, "--elements", "200", "--commits",
             std::to_string(kCommits)});
  ASSERT_EQ(peer.next_line(), "allocated");

  Client client(dds_options());
  const auto handle = client.attach(pool);
  EXPECT_EQ(handle.element_count(), 200u);
  EXPECT_EQ(handle.element_size(), 64u);
  std::mutex seen_mutex;
  std::vector<std::uint64_t> versions;
  int mixed_states = 0;
  int value_mismatches = 0;
  client.subscribe(handle, [&](const pools::Pool& state, const protocol::Update&) {
    std::lock_guard lock(seen_mutex);
    versions.push_back(state.version());
    const auto value = uniform_value(state);
    if (!value) ++mixed_states;
    else if (static_cast<std::uint64_t>(*value) != state.version()) ++value_mismatches;
  });
  peer.say("go");
  ASSERT_EQ(peer.next_line(), "wrote " + std::to_string(kCommits));
  auto reader = client.reader(handle);
  ASSERT_TRUE(eventually("the subscriber reaches the last commit", [&] { return reader.acquire().version() == kCommits; }))
      << "the subscriber reached version " << reader.acquire().version();

  std::lock_guard lock(seen_mutex);
  EXPECT_EQ(mixed_states, 0) << "a subscriber saw half a commit";
  EXPECT_EQ(value_mismatches, 0);
  ASSERT_FALSE(versions.empty());
  EXPECT_EQ(versions.front(), 0u);  // subscribed before the first commit
  for (std::size_t i = 1; i < versions.size(); ++i) EXPECT_GT(versions[i], versions[i - 1]);
  EXPECT_EQ(uniform_value(reader.acquire()), static_cast<float>(kCommits));
}

TEST(DdsTransportIntegrationTest, LateJoinerGetsTheCurrentStateFromTheWriter) {
  const auto pool = unique_pool("late");
  Peer peer({"--pool", pool, "--elements", "50", "--commits", "40",
             "--go-now"});
  ASSERT_EQ(peer.next_line(), "allocated");
  ASSERT_EQ(peer.next_line(), "wrote 40");

  Client client(dds_options());
  const auto handle = client.attach(pool);
  EXPECT_EQ(handle.info_at_attach().version, 40u);
  std::atomic<std::uint64_t> first_version{0};
  std::atomic<int> calls{0};
  client.subscribe(handle, [&](const pools::Pool& state, const protocol::Update& update) {
    if (calls++ == 0) {
      first_version = state.version();
      EXPECT_EQ(update.commits, 0u);  // a snapshot
    }
  });
  auto reader = client.reader(handle);
  EXPECT_EQ(first_version.load(), 40u);
  EXPECT_EQ(reader.acquire().version(), 40u);
  EXPECT_EQ(uniform_value(reader.acquire()), 40.0f);
}

TEST(DdsTransportIntegrationTest, ARestartedWritersCommitsAreTakenThoughItsVersionsStartAgain) {
  const auto pool = unique_pool("restart");
  const std::vector<std::string> args{"--pool", pool, "--elements", "10",
                                      "--go-now"};
  auto first_run = args;
  first_run.insert(first_run.end(), {"--commits", "40"});
  auto first = std::make_unique<Peer>(first_run);
  ASSERT_EQ(first->next_line(), "allocated");
  ASSERT_EQ(first->next_line(), "wrote 40");
  Client client(dds_options());
  const auto handle = client.attach(pool);
  client.subscribe(handle);
  auto reader = client.reader(handle);
  ASSERT_TRUE(eventually("the subscriber reaches version 40", [&] { return reader.acquire().version() == 40; }));

  first.reset();  // the writer exits; the subscriber keeps what it had
  auto second_run = args;
  second_run.insert(second_run.end(), {"--commits", "3"});
  Peer second(second_run);
  ASSERT_EQ(second.next_line(), "allocated");
  ASSERT_EQ(second.next_line(), "wrote 3");
  ASSERT_TRUE(eventually("the subscriber takes the restarted writer's commit 3", [&] { return uniform_value(reader.acquire()) == 3.0f; }))
      << "the subscriber still holds version " << reader.acquire().version();
  EXPECT_EQ(reader.acquire().version(), 3u);
}

TEST(DdsTransportIntegrationTest, WriterInThisProcessReachesASubscriberInThePeerlessCase) {
  // Writer and reader in one process share the domain; the write path is checked here
  // and the bad batches are rejected before anything is published.
  Client writer(writer_options());
  const auto pool = unique_pool("local");
  const auto handle = writer.allocate(pool, protocol::PoolKind::Data, 4, 8);
  Client reader_client(dds_options());
  const auto reader_handle = reader_client.attach(pool);
  reader_client.subscribe(reader_handle);
  auto reader = reader_client.reader(reader_handle);

  const std::vector<float> two{1.5f, 2.5f};
  EXPECT_THROW(
      try { writer.write_element(handle, 4, pools::encode_floats(two)); } catch (const protocol::ProtocolError& e) {
        EXPECT_EQ(e.code(), protocol::ErrorCode::IndexOutOfRange);
        throw;
      },
      protocol::ProtocolError);
  EXPECT_THROW(writer.write_element(handle, 0, pools::encode_floats(std::vector<float>{1.0f})),
               protocol::ProtocolError);
  const auto ack = writer.write_element(handle, 3, pools::encode_floats(two));
  EXPECT_EQ(ack.version, 1u);
  ASSERT_TRUE(eventually("the reader sees the commit", [&] { return reader.acquire().version() == 1; }));
  float got[2];
  std::memcpy(got, reader.acquire().element(3).data(), sizeof got);
  EXPECT_EQ(got[0], 1.5f);
  EXPECT_EQ(got[1], 2.5f);
}

TEST(DdsTransportIntegrationTest, UnknownPoolFailsWithItsName) {
  auto options = dds_options();
  options.request_timeout = 300ms;
  Client client(options);
  try {
    client.attach(unique_pool("nobody-writes-this"));
    FAIL() << "attach of an unpublished pool returned";
  } catch (const protocol::ProtocolError& error) {
    EXPECT_EQ(error.code(), protocol::ErrorCode::UnknownPool);
    EXPECT_NE(std::string(error.what()).find("nobody-writes-this"), std::string::npos) << error.what();
  }
}

TEST(DdsTransportIntegrationTest, AllocatingAPublishedPoolWithAnotherShapeIsRefused) {
  Client first(writer_options());
  const auto pool = unique_pool("shape");
  first.allocate(pool, protocol::PoolKind::Data, 4, 8);
  Client second(writer_options());
  EXPECT_EQ(second.allocate(pool, protocol::PoolKind::Data, 4, 8).element_count(), 4u);  // same shape: attach
  try {
    Client third(writer_options());
    third.allocate(pool, protocol::PoolKind::Data, 5, 8);
    FAIL() << "a second shape for one pool was accepted";
  } catch (const protocol::ProtocolError& error) {
    EXPECT_EQ(error.code(), protocol::ErrorCode::PoolExists);  // as aquapoold answers
    EXPECT_NE(std::string(error.what()).find("not 5 data elements"), std::string::npos) << error.what();
  }
}

// Nothing serialises two writers' versions over DDS, so only the participant that
// published a pool's shape writes it: a second one is refused before it publishes,
// and the owner's commits go on reaching it.
TEST(DdsTransportIntegrationTest, OnlyThePoolsAllocatorWritesIt) {
  Client owner(writer_options());
  const auto pool = unique_pool("one-writer");
  const auto owned = owner.allocate(pool, protocol::PoolKind::Data, 2, 4);
  Client second(writer_options());
  const auto attached = second.allocate(pool, protocol::PoolKind::Data, 2, 4);  // same shape: attach
  second.subscribe(attached);
  auto seen = second.reader(attached);
  try {
    second.write_element(attached, 0, pools::encode_floats(std::vector<float>{9.0f}));
    FAIL() << "a second writer of one pool was let write";
  } catch (const protocol::ProtocolError& error) {
    EXPECT_EQ(error.code(), protocol::ErrorCode::PermissionDenied);
    EXPECT_NE(std::string(error.what()).find("one writer"), std::string::npos) << error.what();
  }
  const auto ack = owner.write_element(owned, 1, pools::encode_floats(std::vector<float>{2.0f}));
  ASSERT_TRUE(eventually("the second client sees the owner's commit", [&] { return seen.acquire().version() == ack.version; }));
  float value = 0;
  std::memcpy(&value, seen.acquire().element(0).data(), sizeof value);
  EXPECT_EQ(value, 0.0f) << "the refused write reached a reader";
}

TEST(DdsTransportIntegrationTest, BrokenConfigIsNamed) {
  auto options = dds_options();
  options.dds_config = "/nonexistent/cyclone.xml";
  try {
    Client client(options);
    FAIL() << "a missing config was accepted";
  } catch (const protocol::ProtocolError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/cyclone.xml"), std::string::npos) << error.what();
  }
}

TEST(DdsTransportIntegrationTest, StatsSayThereIsNoServer) {
  Client client(dds_options());
  EXPECT_THROW(client.stats(), protocol::ProtocolError);
}

}  // namespace
}  // namespace aquapool::client
