#include "pools/pool.hpp"

#include <gtest/gtest.h>

#include "pools/elements.hpp"

#include "thrown_by.hpp"

namespace aquapool::pools {
namespace {

using protocol::ErrorCode;
using testing::thrown_by;

constexpr std::uint32_t kSize = 8;
constexpr std::uint32_t kCount = 4;

Pool make_pool() {
  return Pool(PoolInfo{.pool_id = 3, .name = "scene", .kind = PoolKind::Data, .element_size = kSize,
                       .element_count = kCount, .version = 0});
}

Bytes filled(std::size_t n, std::uint8_t value) { return Bytes(n, std::byte{value}); }

ElementRange range(std::uint32_t first, std::uint32_t count, std::uint8_t value) {
  return {first, count, filled(std::size_t{count} * kSize, value)};
}

std::vector<std::uint64_t> element_versions(const Pool& pool) {
  std::vector<std::uint64_t> versions;
  for (std::uint32_t i = 0; i < pool.element_count(); ++i) versions.push_back(pool.element_version(i));
  return versions;
}

Bytes data_of(const Pool& pool) { return Bytes(pool.data().begin(), pool.data().end()); }

TEST(PoolTest, StartsZeroedAtVersionZero) {
  const Pool pool = make_pool();
  EXPECT_EQ(pool.version(), 0u);
  EXPECT_EQ(data_of(pool), filled(kSize * kCount, 0));
  EXPECT_EQ(element_versions(pool), (std::vector<std::uint64_t>{0, 0, 0, 0}));
}

TEST(PoolTest, CommitWritesTheRangesAndStampsTheirElements) {
  Pool pool = make_pool();
  const std::vector<ElementRange> first = {range(1, 2, 0xaa)};
  EXPECT_EQ(pool.commit(first, 100, 150), 1u);
  EXPECT_EQ(pool.commit_time_ns(), 100);
  EXPECT_EQ(pool.present_at_ns(), 150);

  const std::vector<ElementRange> second = {range(0, 1, 0xbb), range(3, 1, 0xcc)};
  EXPECT_EQ(pool.commit(second, 200, 0), 2u);
  EXPECT_EQ(pool.version(), 2u);
  EXPECT_EQ(pool.info().version, 2u);
  EXPECT_EQ(pool.commit_time_ns(), 200);
  EXPECT_EQ(pool.present_at_ns(), 0);

  EXPECT_EQ(element_versions(pool), (std::vector<std::uint64_t>{2, 1, 1, 2}));
  const auto element = [&](std::uint32_t i) { return Bytes(pool.element(i).begin(), pool.element(i).end()); };
  EXPECT_EQ(element(0), filled(kSize, 0xbb));
  EXPECT_EQ(element(1), filled(kSize, 0xaa));
  EXPECT_EQ(element(2), filled(kSize, 0xaa));
  EXPECT_EQ(element(3), filled(kSize, 0xcc));
}

TEST(PoolTest, BatchWithOneBadRangeChangesNothing) {
  const struct {
    const char* name;
    ElementRange bad;
    ErrorCode code;
  } cases[] = {
      {"past the end", range(3, 2, 0xee), ErrorCode::IndexOutOfRange},
      {"short bytes", {1, 1, filled(kSize - 1, 0xee)}, ErrorCode::WrongElementSize},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    Pool pool = make_pool();
    pool.commit(std::vector{range(0, 4, 0x11)}, 10, 20);
    const Bytes before = data_of(pool);

    const std::vector<ElementRange> batch = {range(0, 2, 0x22), c.bad};
    const auto error = thrown_by([&] { pool.commit(batch, 30, 40); });
    EXPECT_EQ(error.code(), c.code);
    EXPECT_EQ(data_of(pool), before);
    EXPECT_EQ(pool.version(), 1u);
    EXPECT_EQ(pool.commit_time_ns(), 10);
    EXPECT_EQ(pool.present_at_ns(), 20);
    EXPECT_EQ(element_versions(pool), (std::vector<std::uint64_t>{1, 1, 1, 1}));
  }
}

TEST(PoolTest, ValidateNamesTheBadRange) {
  const Pool pool = make_pool();
  const struct {
    const char* name;
    std::vector<ElementRange> batch;
    ErrorCode code;
    const char* message;
  } cases[] = {
      {"empty batch", {}, ErrorCode::InvalidArgument, "write batch to 'scene' is empty"},
      {"zero count", {range(2, 0, 0)}, ErrorCode::IndexOutOfRange,
       "elements 2..2 are outside pool 'scene' of 4 elements"},
      {"first past the end", {range(4, 1, 0)}, ErrorCode::IndexOutOfRange,
       "elements 4..5 are outside pool 'scene' of 4 elements"},
      {"end past the end", {range(0, 1, 0), range(2, 3, 0)}, ErrorCode::IndexOutOfRange,
       "elements 2..5 are outside pool 'scene' of 4 elements"},
      // first + count would wrap in 32 bits and look like a small range.
      {"wrapping end", {{0xffffffff, 2, filled(2 * kSize, 0)}}, ErrorCode::IndexOutOfRange,
       "elements 4294967295..4294967297 are outside pool 'scene' of 4 elements"},
      {"too few bytes", {{0, 2, filled(kSize, 0)}}, ErrorCode::WrongElementSize,
       "8 bytes for 2 elements of pool 'scene', expected 16"},
      {"too many bytes", {{3, 1, filled(kSize + 4, 0)}}, ErrorCode::WrongElementSize,
       "12 bytes for 1 elements of pool 'scene', expected 8"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto error = pool.validate(c.batch);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->code, c.code) << protocol::error_code_name(error->code);
    EXPECT_EQ(error->message, c.message);
  }
  EXPECT_EQ(pool.validate(std::vector{range(0, 4, 0)}), std::nullopt);
}

TEST(PoolTest, ElementIndexOutOfRangeIsTyped) {
  const Pool pool = make_pool();
  const auto error = thrown_by([&] { (void)pool.element(kCount); });
  EXPECT_EQ(error.code(), ErrorCode::IndexOutOfRange);
  EXPECT_STREQ(error.what(), "index_out_of_range: element 4 of pool 'scene' (4 elements)");
}

protocol::Update update_at(std::uint64_t version, std::vector<ElementRange> ranges) {
  return {.pool_id = 3, .version = version, .commit_time_ns = 70, .present_at_ns = 80, .commits = 1,
          .ranges = std::move(ranges)};
}

TEST(PoolTest, ApplyUpdateTakesTheServersVersion) {
  Pool replica = make_pool();
  EXPECT_TRUE(replica.apply_update(update_at(7, {range(2, 2, 0x33)})));
  EXPECT_EQ(replica.version(), 7u);
  EXPECT_EQ(replica.commit_time_ns(), 70);
  EXPECT_EQ(replica.present_at_ns(), 80);
  EXPECT_EQ(element_versions(replica), (std::vector<std::uint64_t>{0, 0, 7, 7}));
  EXPECT_EQ(Bytes(replica.element(3).begin(), replica.element(3).end()), filled(kSize, 0x33));
}

TEST(PoolTest, ApplyUpdateIgnoresStaleVersions) {
  Pool replica = make_pool();
  ASSERT_TRUE(replica.apply_update(update_at(7, {range(0, 4, 0x44)})));
  const Bytes before = data_of(replica);
  for (std::uint64_t stale : {7u, 6u, 0u}) {
    SCOPED_TRACE(stale);
    EXPECT_FALSE(replica.apply_update(update_at(stale, {range(0, 1, 0x55)})));
    EXPECT_EQ(replica.version(), 7u);
    EXPECT_EQ(data_of(replica), before);
  }
}

TEST(PoolTest, ApplyUpdateWithABadRangeChangesNothing) {
  Pool replica = make_pool();
  const auto error = thrown_by([&] { replica.apply_update(update_at(9, {range(0, 1, 0x66), range(3, 2, 0x66)})); });
  EXPECT_EQ(error.code(), ErrorCode::IndexOutOfRange);
  EXPECT_EQ(replica.version(), 0u);
  EXPECT_EQ(data_of(replica), filled(kSize * kCount, 0));
}

TEST(PoolTest, SnapshotMovesTheWholePoolToAReplica) {
  Pool server = make_pool();
  server.commit(std::vector{range(0, 1, 0x77)}, 5, 6);
  server.commit(std::vector{range(2, 2, 0x88)}, 7, 8);

  Pool replica = make_pool();
  replica.apply_snapshot(server.snapshot());
  EXPECT_EQ(replica.version(), 2u);
  EXPECT_EQ(replica.commit_time_ns(), 7);
  EXPECT_EQ(replica.present_at_ns(), 8);
  EXPECT_EQ(data_of(replica), data_of(server));
  // Per-element history is not in a snapshot: every element is as of its version.
  EXPECT_EQ(element_versions(replica), (std::vector<std::uint64_t>{2, 2, 2, 2}));
}

TEST(PoolTest, CatchingUpCopiesWhatChangedSinceItsVersionAndEndsEqual) {
  Pool newer = make_pool();
  newer.commit(std::vector{range(0, 4, 0x11)}, 1, 1);
  Pool older = newer;  // at version 1
  newer.commit(std::vector{range(1, 1, 0x22)}, 2, 2);
  newer.commit(std::vector{range(3, 1, 0x33), range(2, 1, 0x44)}, 3, 4);
  older.catch_up_to(newer);
  EXPECT_EQ(older.version(), 3u);
  EXPECT_EQ(older.commit_time_ns(), 3);
  EXPECT_EQ(older.present_at_ns(), 4);
  EXPECT_EQ(data_of(older), data_of(newer));
  EXPECT_EQ(element_versions(older), (std::vector<std::uint64_t>{1, 2, 3, 3}));
  older.catch_up_to(newer);  // nothing newer: nothing changes
  EXPECT_EQ(data_of(older), data_of(newer));
}

TEST(PoolTest, CatchingUpToAnOlderCopyOrAnotherShapeIsRefused) {
  Pool newer = make_pool();
  newer.commit(std::vector{range(0, 1, 0x11)}, 1, 1);
  Pool older = make_pool();
  EXPECT_THROW(older.catch_up_to(Pool(PoolInfo{.pool_id = 3, .name = "scene", .kind = PoolKind::Data,
                                                .element_size = kSize, .element_count = kCount + 1})),
               std::logic_error);
  EXPECT_THROW(newer.catch_up_to(older), std::logic_error);
  EXPECT_EQ(newer.version(), 1u);
}

TEST(PoolTest, SnapshotOfAnotherShapeIsRejected) {
  const Pool server = make_pool();
  const struct {
    const char* name;
    std::uint32_t size, count;
    std::size_t data_bytes;
    const char* message;
  } cases[] = {
      {"element size", 4, kCount, 4 * kCount, "snapshot of pool 'scene' has shape 4×4, expected 4×8"},
      {"element count", kSize, 5, 5 * kSize, "snapshot of pool 'scene' has shape 5×8, expected 4×8"},
      {"data length", kSize, kCount, kSize * kCount - 1, "snapshot of pool 'scene' has shape 4×8, expected 4×8"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    auto snapshot = server.snapshot();
    snapshot.pool.element_size = c.size;
    snapshot.pool.element_count = c.count;
    snapshot.pool.version = 9;
    snapshot.data = filled(c.data_bytes, 0x99);

    Pool replica = make_pool();
    const auto error = thrown_by([&] { replica.apply_snapshot(snapshot); });
    EXPECT_EQ(error.code(), ErrorCode::WrongElementSize);
    EXPECT_EQ(error.what(), std::string("wrong_element_size: ") + c.message);
    EXPECT_EQ(replica.version(), 0u);
    EXPECT_EQ(data_of(replica), filled(kSize * kCount, 0));
  }
}

TEST(PoolTest, MakeUpdateCarriesTheCurrentValuesOfTheRanges) {
  Pool pool = make_pool();
  pool.commit(std::vector{range(0, 4, 0x10)}, 11, 12);
  pool.commit(std::vector{range(1, 1, 0x20)}, 13, 14);
  const std::vector<ElementRange> wanted = {{0, 2, {}}, {3, 1, {}}};
  const auto update = make_update(pool, wanted, 2);
  EXPECT_EQ(update.pool_id, 3u);
  EXPECT_EQ(update.version, 2u);
  EXPECT_EQ(update.commit_time_ns, 13);
  EXPECT_EQ(update.present_at_ns, 14);
  EXPECT_EQ(update.commits, 2u);
  Bytes first_two = filled(kSize, 0x10);
  first_two.resize(2 * kSize, std::byte{0x20});
  const std::vector<ElementRange> expected = {{0, 2, first_two}, {3, 1, filled(kSize, 0x10)}};
  EXPECT_EQ(update.ranges, expected);
}

}  // namespace
}  // namespace aquapool::pools
