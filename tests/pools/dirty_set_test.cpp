#include "pools/pool.hpp"

#include <gtest/gtest.h>

#include <utility>

#include "pools/elements.hpp"

namespace aquapool::pools {
namespace {

constexpr std::uint32_t kSize = 4;

Pool make_pool(std::uint32_t count) {
  return Pool(PoolInfo{.pool_id = 1, .name = "dirty", .kind = PoolKind::Data, .element_size = kSize,
                       .element_count = count, .version = 0});
}

// Element i holds the byte i & 0xff, so a range's values show where they came from.
void fill_with_indices(Pool& pool) {
  Bytes bytes(pool.data().size());
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::byte>(i / kSize);
  pool.commit(std::vector<ElementRange>{{0, pool.element_count(), bytes}}, 1, 2);
}

using IndexRun = std::pair<std::uint32_t, std::uint32_t>;  // first, count

std::vector<ElementRange> marks(std::initializer_list<IndexRun> runs) {
  std::vector<ElementRange> ranges;
  for (const auto& [first, count] : runs) ranges.push_back({first, count, {}});
  return ranges;
}

std::vector<IndexRun> runs_of(const protocol::Update& update) {
  std::vector<IndexRun> runs;
  for (const auto& r : update.ranges) runs.emplace_back(r.first, r.count);
  return runs;
}

TEST(DirtySetTest, StartsEmpty) {
  DirtySet dirty(10);
  EXPECT_TRUE(dirty.empty());
  EXPECT_EQ(dirty.commits(), 0u);
}

TEST(DirtySetTest, MarkingTwiceCoalescesIntoOneRangeAndCountsBothCommits) {
  Pool pool = make_pool(10);
  DirtySet dirty(10);
  dirty.mark(marks({{2, 3}}));
  dirty.mark(marks({{2, 3}}));
  EXPECT_FALSE(dirty.empty());
  EXPECT_EQ(dirty.commits(), 2u);

  const auto update = dirty.take_update(pool);
  EXPECT_EQ(runs_of(update), (std::vector<IndexRun>{{2, 3}}));
  EXPECT_EQ(update.commits, 2u);
}

TEST(DirtySetTest, TakeUpdateCarriesCurrentValuesAndClears) {
  Pool pool = make_pool(10);
  DirtySet dirty(10);
  dirty.mark(marks({{4, 2}}));
  // A commit after the mark: the update must carry the newest value, not the old one.
  pool.commit(std::vector<ElementRange>{{4, 2, Bytes(2 * kSize, std::byte{0x5a})}}, 30, 40);
  dirty.mark(marks({{4, 2}}));

  const auto update = dirty.take_update(pool);
  EXPECT_EQ(update.pool_id, 1u);
  EXPECT_EQ(update.version, pool.version());
  EXPECT_EQ(update.commit_time_ns, 30);
  EXPECT_EQ(update.present_at_ns, 40);
  ASSERT_EQ(update.ranges.size(), 1u);
  EXPECT_EQ(update.ranges[0].bytes, Bytes(2 * kSize, std::byte{0x5a}));

  EXPECT_TRUE(dirty.empty());
  const auto next = dirty.take_update(pool);
  EXPECT_TRUE(next.ranges.empty());
  EXPECT_EQ(next.commits, 0u);
}

TEST(DirtySetTest, BuildsMaximalRunsAcrossWordBoundaries) {
  const struct {
    const char* name;
    std::uint32_t count;
    std::vector<ElementRange> marked;
    std::vector<IndexRun> expected;
  } cases[] = {
      {"adjacent marks join", 10, marks({{0, 2}, {2, 3}}), {{0, 5}}},
      {"overlapping marks join", 10, marks({{1, 4}, {3, 4}}), {{1, 6}}},
      {"gaps stay apart", 10, marks({{0, 1}, {2, 1}, {9, 1}}), {{0, 1}, {2, 1}, {9, 1}}},
      {"63..65 across the first word", 130, marks({{63, 3}}), {{63, 3}}},
      {"63 and 65 around the boundary", 130, marks({{63, 1}, {65, 1}}), {{63, 1}, {65, 1}}},
      {"last bit of a word", 130, marks({{63, 1}}), {{63, 1}}},
      {"first bit of a word", 130, marks({{64, 1}}), {{64, 1}}},
      {"one whole word", 130, marks({{64, 64}}), {{64, 64}}},
      {"every element", 130, marks({{0, 130}}), {{0, 130}}},
      {"last element", 130, marks({{129, 1}}), {{129, 1}}},
      {"last element at a word's end", 128, marks({{127, 1}}), {{127, 1}}},
      {"run into the last element", 128, marks({{100, 28}}), {{100, 28}}},
      {"first and last", 65, marks({{0, 1}, {64, 1}}), {{0, 1}, {64, 1}}},
      {"marked in reverse order", 200, marks({{150, 10}, {10, 120}}), {{10, 120}, {150, 10}}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    Pool pool = make_pool(c.count);
    fill_with_indices(pool);
    DirtySet dirty(c.count);
    dirty.mark(c.marked);

    const auto update = dirty.take_update(pool);
    EXPECT_EQ(runs_of(update), c.expected);
    for (const auto& r : update.ranges) {
      ASSERT_EQ(r.bytes.size(), std::size_t{r.count} * kSize);
      EXPECT_EQ(r.bytes.front(), static_cast<std::byte>(r.first));
      EXPECT_EQ(r.bytes.back(), static_cast<std::byte>(r.first + r.count - 1));
    }
    EXPECT_FALSE(pool.validate(update.ranges).has_value());
  }
}

TEST(DirtySetTest, MarkAllCoversThePool) {
  Pool pool = make_pool(70);
  DirtySet dirty(70);
  dirty.mark(marks({{3, 1}}));
  dirty.mark_all(70);
  EXPECT_EQ(dirty.commits(), 2u);
  const auto update = dirty.take_update(pool);
  EXPECT_EQ(runs_of(update), (std::vector<IndexRun>{{0, 70}}));
  EXPECT_EQ(update.commits, 2u);
}

}  // namespace
}  // namespace aquapool::pools
