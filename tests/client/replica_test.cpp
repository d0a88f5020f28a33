#include "client/replica.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>

#include "client/triple_buffer.hpp"
#include "pools/elements.hpp"

namespace aquapool::client {
namespace {

using protocol::ErrorCode;

constexpr std::uint32_t kElements = 64;
constexpr std::uint32_t kFloats = 16;

protocol::Snapshot empty_snapshot(std::uint64_t version = 0) {
  protocol::Snapshot s;
  s.pool = {7, "scene", protocol::PoolKind::Data, kFloats * 4, kElements, version};
  s.data.assign(std::size_t{kFloats} * 4 * kElements, std::byte{0});
  return s;
}

// A commit that sets every element to `value`: a reader that sees two values in one
// state has seen half a commit.
protocol::Update uniform_update(std::uint64_t version, float value) {
  protocol::Update u;
  u.pool_id = 7;
  u.version = version;
  u.commit_time_ns = static_cast<std::int64_t>(version);
  std::vector<float> floats(std::size_t{kFloats} * kElements, value);
  u.ranges.push_back({0, kElements, pools::encode_floats(floats)});
  return u;
}

float uniform_value(const pools::Pool& pool) {
  const auto first = pools::decode_floats(pool.element(0))[0];
  for (std::uint32_t i = 0; i < pool.element_count(); ++i) {
    for (const float f : pools::decode_floats(pool.element(i))) {
      if (f != first) ADD_FAILURE() << "element " << i << " holds " << f << " next to " << first;
    }
  }
  return first;
}

TEST(TripleBufferTest, ReaderSeesNewestPublishedValue) {
  TripleBuffer<int> buffer(0);
  EXPECT_EQ(buffer.acquire(), 0);
  buffer.back() = 1;
  buffer.publish();
  buffer.back() = 2;
  buffer.publish();
  EXPECT_EQ(buffer.acquire(), 2);
  EXPECT_EQ(buffer.acquire(), 2);  // nothing new: the same slot again
  buffer.back() = 3;
  buffer.publish();
  EXPECT_EQ(buffer.acquire(), 3);
}

TEST(ReplicaTest, UpdatesApplyInVersionOrderAndOldOnesAreIgnored) {
  Replica replica(empty_snapshot(5));
  EXPECT_FALSE(replica.apply_update(uniform_update(5, 1.0f)));
  EXPECT_TRUE(replica.apply_update(uniform_update(6, 2.0f)));
  EXPECT_FALSE(replica.apply_update(uniform_update(4, 3.0f)));
  const auto& state = replica.acquire();
  EXPECT_EQ(state.version(), 6u);
  EXPECT_EQ(uniform_value(state), 2.0f);
}

TEST(ReplicaTest, SnapshotWithOlderVersionIsAnEpochChangeAndIsTaken) {
  Replica replica(empty_snapshot(10));
  EXPECT_FALSE(replica.apply_snapshot(empty_snapshot(12)));
  EXPECT_TRUE(replica.apply_snapshot(empty_snapshot(3)));
  EXPECT_EQ(replica.acquire().version(), 3u);
}

TEST(ReplicaTest, SnapshotOfAnotherShapeIsRefused) {
  Replica replica(empty_snapshot());
  auto other = empty_snapshot();
  other.pool.element_count = kElements / 2;
  other.data.resize(other.data.size() / 2);
  try {
    replica.apply_snapshot(other);
    FAIL() << "a snapshot of another shape was taken";
  } catch (const protocol::ProtocolError& e) {
    EXPECT_EQ(e.code(), ErrorCode::WrongElementSize);
  }
}

// A commit that sets one element to `value`.
protocol::Update sparse_update(std::uint64_t version, std::uint32_t element, float value) {
  protocol::Update u;
  u.pool_id = 7;
  u.version = version;
  std::vector<float> floats(kFloats, value);
  u.ranges.push_back({element, 1, pools::encode_floats(floats)});
  return u;
}

// The published slots are filled by catching up on what each missed; a reader that
// takes the state now and then, across a snapshot from another history (versions
// going back), always sees exactly the working copy.
TEST(ReplicaTest, EveryPublishedStateIsTheWorkingCopyAcrossSparseUpdatesAndSnapshots) {
  Replica replica(empty_snapshot(0));
  auto expect_published_is_working = [&](std::uint64_t step) {
    SCOPED_TRACE(step);
    const auto& published = replica.acquire();
    const auto& working = replica.working();
    EXPECT_EQ(published.version(), working.version());
    EXPECT_TRUE(std::ranges::equal(published.data(), working.data()));
    EXPECT_TRUE(std::ranges::equal(published.element_versions(), working.element_versions()));
  };
  std::uint64_t version = 0;
  for (std::uint64_t step = 1; step <= 200; ++step) {
    if (step == 90) {
      auto restarted = empty_snapshot(7);  // another server's history, older than this one
      for (auto& byte : restarted.data) byte = std::byte{0x5a};
      replica.apply_snapshot(restarted);
      version = 7;
    } else {
      replica.apply_update(sparse_update(++version, static_cast<std::uint32_t>((step * 37) % kElements),
                                         static_cast<float>(step)));
    }
    if (step % 7 == 0 || step % 11 == 0 || (step >= 88 && step <= 92)) expect_published_is_working(step);
  }
  expect_published_is_working(0);
}

TEST(ReplicaTest, OnlyOneReaderAtATime) {
  auto replica = std::make_shared<Replica>(empty_snapshot());
  {
    ReplicaReader first(replica);
    EXPECT_THROW(ReplicaReader second(replica), std::logic_error);
    ReplicaReader moved(std::move(first));
    EXPECT_THROW(ReplicaReader third(replica), std::logic_error);
  }
  EXPECT_NO_THROW(ReplicaReader again(replica));
}

TEST(ReplicaTest, ReaderThreadNeverObservesATornCommit) {
  Replica replica(empty_snapshot());
  constexpr std::uint64_t kCommits = 3000;
  std::atomic<bool> done{false};
  std::uint64_t observed = 0;
  std::uint64_t last_version = 0;

  std::thread reader_thread([&] {
    while (!done.load()) {
      const auto& state = replica.acquire();
      // Versions only grow, and every state is one whole commit: value == version.
      EXPECT_GE(state.version(), last_version);
      last_version = state.version();
      EXPECT_EQ(uniform_value(state), static_cast<float>(state.version()));
      ++observed;
    }
  });
  for (std::uint64_t v = 1; v <= kCommits; ++v) ASSERT_TRUE(replica.apply_update(uniform_update(v, static_cast<float>(v))));
  done.store(true);
  reader_thread.join();

  EXPECT_GT(observed, 0u);
  EXPECT_EQ(replica.acquire().version(), kCommits);
  EXPECT_EQ(uniform_value(replica.acquire()), static_cast<float>(kCommits));
}

}  // namespace
}  // namespace aquapool::client
