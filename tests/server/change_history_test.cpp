#include "server/change_history.hpp"

#include <gtest/gtest.h>

#include "server/pool_registry.hpp"

namespace aquapool::server {
namespace {

using protocol::ElementRange;

std::vector<ElementRange> one(std::uint32_t first, std::uint32_t count = 1) { return {{first, count, {}}}; }

// The elements `dirty` marks, as (first, count) runs, via the update it builds.
std::vector<std::pair<std::uint32_t, std::uint32_t>> runs(pools::DirtySet& dirty, std::uint32_t elements) {
  pools::Pool pool(protocol::PoolInfo{1, "p", protocol::PoolKind::Data, 4, elements, 0});
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& r : dirty.take_update(pool).ranges) out.emplace_back(r.first, r.count);
  return out;
}

TEST(ChangeHistoryTest, MarksEveryElementChangedAfterTheHeldVersionOnceEach) {
  ChangeHistory history(16);
  history.record(1, one(0));
  history.record(2, one(5, 2));
  history.record(3, one(6, 3));
  pools::DirtySet dirty(16);
  ASSERT_TRUE(history.changes_since(1, 3, dirty));
  EXPECT_EQ(dirty.commits(), 2u);
  EXPECT_EQ(runs(dirty, 16), (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{5, 4}}));
}

TEST(ChangeHistoryTest, DegenerateVersionsAreAnsweredSafely) {
  ChangeHistory history(8);
  pools::DirtySet dirty(8);
  EXPECT_TRUE(history.changes_since(0, 0, dirty)) << "nothing committed, nothing held: nothing to send";
  EXPECT_TRUE(dirty.empty());
  EXPECT_FALSE(history.changes_since(0, 3, dirty)) << "no history at all for three commits";
  history.record(1, one(2));
  EXPECT_TRUE(history.changes_since(1, 1, dirty));
  EXPECT_TRUE(dirty.empty());
  EXPECT_FALSE(history.changes_since(2, 1, dirty)) << "a held version newer than the pool's";
  EXPECT_FALSE(history.changes_since(0, 2, dirty)) << "the history does not reach the current version";
  EXPECT_TRUE(dirty.empty());
}

TEST(ChangeHistoryTest, ForgetsTheOldestCommitsBeyondItsBounds) {
  ChangeHistory history(4);
  for (std::uint64_t v = 1; v <= ChangeHistory::kMaxCommits + 10; ++v) history.record(v, one(1));
  EXPECT_EQ(history.commits(), ChangeHistory::kMaxCommits);
  pools::DirtySet dirty(4);
  EXPECT_FALSE(history.changes_since(5, ChangeHistory::kMaxCommits + 10, dirty));
  EXPECT_TRUE(history.changes_since(10, ChangeHistory::kMaxCommits + 10, dirty));
}

TEST(ChangeHistoryTest, AScatteredCommitIsRememberedAsEverythingChanged) {
  constexpr std::uint32_t kElements = 2 * ChangeHistory::kMaxRanges;
  ChangeHistory history(kElements);
  std::vector<ElementRange> every_other;
  for (std::uint32_t i = 0; i < kElements; i += 2) every_other.push_back({i, 1, {}});
  history.record(1, every_other);
  pools::DirtySet dirty(kElements);
  ASSERT_TRUE(history.changes_since(0, 1, dirty));
  EXPECT_EQ(runs(dirty, kElements), (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, kElements}}));
}

TEST(PoolRegistryResumeTest, ResumeSaysWhetherItSendsChangesOrASnapshot) {
  PoolRegistry registry(protocol::kDefaultMaxMessageSize);
  const auto info = std::get<protocol::PoolInfo>(registry.allocate({"scene", protocol::PoolKind::Data, 8, 4}));
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(std::holds_alternative<protocol::WriteAck>(
        registry.commit({info.pool_id, 0, {{2, 1, protocol::Bytes(4, std::byte{1})}}}, 100 + i)));
  }
  const auto changes = registry.resume({info.pool_id, registry.history_id(), 1});
  ASSERT_TRUE(changes);
  EXPECT_EQ(changes->mode, protocol::ResumeMode::Changes);
  EXPECT_EQ(changes->update.version, 3u);
  EXPECT_EQ(changes->update.commits, 2u);
  ASSERT_EQ(changes->update.ranges.size(), 1u);
  EXPECT_EQ(changes->update.ranges[0].first, 2u);

  const auto other_run = registry.resume({info.pool_id, registry.history_id() + 1, 1});
  EXPECT_EQ(other_run->mode, protocol::ResumeMode::FullSnapshot) << "a version of another server run";
  EXPECT_EQ(other_run->update.commits, 0u);
  ASSERT_EQ(other_run->update.ranges.size(), 1u);
  EXPECT_EQ(other_run->update.ranges[0].count, 8u);

  EXPECT_EQ(registry.resume({info.pool_id, 0, 0})->mode, protocol::ResumeMode::FullSnapshot) << "no history id";
  EXPECT_EQ(registry.resume({info.pool_id, registry.history_id(), 9})->mode, protocol::ResumeMode::FullSnapshot)
      << "a held version newer than the pool's";
  EXPECT_FALSE(registry.resume({99, registry.history_id(), 0})) << "unknown pool";
}

}  // namespace
}  // namespace aquapool::server
