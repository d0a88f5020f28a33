// The commit-marker rules without DDS: every interleaving of element samples and
// markers yields whole commits only, a late joiner rebuilds the newest whole state,
// live commits come from their markers alone, and a marker that can no longer arrive
// is reported instead of drawn around.
#include "client/dds/commit_assembler.hpp"

#include <algorithm>

#include <gtest/gtest.h>

namespace aquapool::client::dds {
namespace {

protocol::PoolInfo shape(std::uint32_t count) { return {7, "p", protocol::PoolKind::Data, 4, count, 0}; }

ElementArrival element(std::uint32_t index, std::uint64_t version, std::uint8_t value) {
  return {index, version, protocol::Bytes(4, std::byte{value})};
}

// Commit `version` changed `elements`, each of which it set to `value`.
MarkerArrival marker(std::uint64_t version, std::vector<std::uint32_t> elements, std::uint8_t value = 0) {
  protocol::Bytes values(elements.size() * 4, std::byte{value});
  return {version, static_cast<std::int64_t>(version) * 10, 0, std::move(elements), std::move(values)};
}

TEST(CommitAssemblerTest, WaitsForTheFirstMarkerBeforeAnySnapshot) {
  CommitAssembler assembler(shape(2));
  ASSERT_TRUE(assembler.add_element(element(0, 1, 5)));
  const auto out = assembler.drain();
  EXPECT_FALSE(out.snapshot);
  EXPECT_FALSE(assembler.has_snapshot());
}

TEST(CommitAssemblerTest, EmptyFirstMarkerGivesAZeroSnapshot) {
  CommitAssembler assembler(shape(3));
  ASSERT_TRUE(assembler.add_marker(marker(0, {})));
  const auto out = assembler.drain();
  ASSERT_TRUE(out.snapshot);
  EXPECT_EQ(out.snapshot->pool.version, 0u);
  EXPECT_EQ(out.snapshot->pool.pool_id, 7u);
  EXPECT_EQ(out.snapshot->data, protocol::Bytes(12, std::byte{0}));
}

TEST(CommitAssemblerTest, LiveCommitsComeWholeFromTheirMarkersAlone) {
  CommitAssembler assembler(shape(2));
  assembler.add_marker(marker(0, {}));
  assembler.drain();
  assembler.add_element(element(0, 1, 7));  // not needed, and not mixed in
  assembler.add_marker(marker(1, {0, 1}, 9));
  const auto out = assembler.drain();
  ASSERT_TRUE(out.update);
  EXPECT_EQ(out.update->version, 1u);
  EXPECT_EQ(out.update->commit_time_ns, 10);
  ASSERT_EQ(out.update->ranges.size(), 1u);
  EXPECT_EQ(out.update->ranges[0].first, 0u);
  EXPECT_EQ(out.update->ranges[0].count, 2u);
  EXPECT_EQ(out.update->ranges[0].bytes, protocol::Bytes(8, std::byte{9}));
}

TEST(CommitAssemblerTest, MarkersTakenTogetherBecomeOneUpdateOfTheNewestValues) {
  CommitAssembler assembler(shape(4));
  assembler.add_marker(marker(0, {}));
  assembler.drain();
  assembler.add_marker(marker(1, {0, 1}, 1));
  assembler.add_marker(marker(2, {1}, 2));
  assembler.add_marker(marker(3, {3}, 3));
  const auto out = assembler.drain();
  ASSERT_TRUE(out.update);
  EXPECT_EQ(out.update->version, 3u);
  EXPECT_EQ(out.update->commits, 3u);
  EXPECT_EQ(out.update->commit_time_ns, 30);
  ASSERT_EQ(out.update->ranges.size(), 2u);
  protocol::Bytes first_two(4, std::byte{1});
  first_two.insert(first_two.end(), 4, std::byte{2});
  EXPECT_EQ(out.update->ranges[0], (protocol::ElementRange{0, 2, first_two}));
  EXPECT_EQ(out.update->ranges[1], (protocol::ElementRange{3, 1, protocol::Bytes(4, std::byte{3})}));
  EXPECT_FALSE(assembler.drain().update) << "nothing is applied twice";
}

TEST(CommitAssemblerTest, ConsecutiveElementsBecomeOneRangeAndOthersTheirOwn) {
  CommitAssembler assembler(shape(8));
  assembler.add_marker(marker(0, {}));
  assembler.drain();
  assembler.add_marker(marker(1, {2, 3, 5}, 1));
  const auto out = assembler.drain();
  ASSERT_TRUE(out.update);
  const auto& ranges = out.update->ranges;
  ASSERT_EQ(ranges.size(), 2u);
  EXPECT_EQ(ranges[0], (protocol::ElementRange{2, 2, protocol::Bytes(8, std::byte{1})}));
  EXPECT_EQ(ranges[1], (protocol::ElementRange{5, 1, protocol::Bytes(4, std::byte{1})}));
}

TEST(CommitAssemblerTest, LateJoinerRebuildsAtItsMarkerWithoutLaterElementsLeakingIn) {
  CommitAssembler assembler(shape(1));
  assembler.add_element(element(0, 1, 1));
  assembler.add_element(element(0, 2, 2));  // commit 2's element came before marker 2
  assembler.add_marker(marker(1, {0}, 1));
  auto out = assembler.drain();
  ASSERT_TRUE(out.snapshot);
  EXPECT_EQ(out.snapshot->pool.version, 1u);
  EXPECT_EQ(out.snapshot->data, protocol::Bytes(4, std::byte{1}));
  assembler.add_marker(marker(2, {0}, 2));
  out = assembler.drain();
  ASSERT_TRUE(out.update);
  EXPECT_EQ(out.update->ranges[0].bytes, protocol::Bytes(4, std::byte{2}));
}

TEST(CommitAssemblerTest, LateJoinerMidCommitRebuildsTheLastWholeCommit) {
  CommitAssembler assembler(shape(2));
  // Replayed: commit 3 wrote both elements, commit 4 only element 0 so far.
  assembler.add_element(element(0, 3, 3));
  assembler.add_element(element(1, 3, 3));
  assembler.add_element(element(0, 4, 4));
  assembler.add_marker(marker(3, {0, 1}, 3));
  auto out = assembler.drain();
  ASSERT_TRUE(out.snapshot);
  EXPECT_EQ(out.snapshot->pool.version, 3u);
  EXPECT_EQ(out.snapshot->data, protocol::Bytes(8, std::byte{3}));
  assembler.add_marker(marker(4, {0, 1}, 4));
  out = assembler.drain();
  ASSERT_TRUE(out.update);
  EXPECT_EQ(out.update->version, 4u);
  EXPECT_EQ(out.update->ranges[0].bytes, protocol::Bytes(8, std::byte{4}));
}

TEST(CommitAssemblerTest, LateJoinerWhoseHistoryStartsAfterTheMarkerWaitsForTheNext) {
  CommitAssembler assembler(shape(1));
  assembler.add_element(element(0, 6, 6));  // element 0's value at 5 has rolled out
  assembler.add_marker(marker(5, {}));
  EXPECT_FALSE(assembler.drain().snapshot);
  assembler.add_marker(marker(6, {0}, 6));
  const auto out = assembler.drain();
  ASSERT_TRUE(out.snapshot);
  EXPECT_EQ(out.snapshot->pool.version, 6u);
}

TEST(CommitAssemblerTest, OfTwoElementSamplesOfOneVersionTheLaterWins) {
  CommitAssembler assembler(shape(1));
  assembler.add_element(element(0, 1, 1));
  assembler.add_element(element(0, 1, 2));  // one batch wrote element 0 twice
  assembler.add_marker(marker(1, {0, 0}, 2));
  const auto out = assembler.drain();
  ASSERT_TRUE(out.snapshot);
  EXPECT_EQ(out.snapshot->data, protocol::Bytes(4, std::byte{2}));
}

TEST(CommitAssemblerTest, MissingMarkerIsReportedLost) {
  CommitAssembler assembler(shape(1));
  assembler.add_marker(marker(0, {}));
  assembler.drain();
  assembler.add_marker(marker(2, {0}, 2));  // marker 1 never came
  EXPECT_TRUE(assembler.drain().lost);
}

TEST(CommitAssemblerTest, RejectsSamplesThatDoNotFitTheShape) {
  CommitAssembler assembler(shape(2));
  EXPECT_FALSE(assembler.add_element(element(2, 1, 1)));
  EXPECT_FALSE(assembler.add_element({0, 1, protocol::Bytes(3)}));
  EXPECT_FALSE(assembler.add_marker(marker(1, {0, 5})));
  auto short_values = marker(1, {0, 1});
  short_values.values.resize(7);
  EXPECT_FALSE(assembler.add_marker(short_values));
  EXPECT_TRUE(assembler.add_marker(marker(0, {})));
}

TEST(CommitAssemblerTest, DuplicateNamesApplyInWrittenOrderAndReplaysAreHarmless) {
  CommitAssembler assembler(shape(1));
  assembler.add_marker(marker(0, {}));
  assembler.drain();
  auto twice = marker(1, {0, 0});
  std::fill(twice.values.begin() + 4, twice.values.end(), std::byte{2});  // the second write wins
  assembler.add_marker(twice);
  assembler.add_marker(twice);
  auto out = assembler.drain();
  ASSERT_TRUE(out.update);
  ASSERT_EQ(out.update->ranges.size(), 1u);
  EXPECT_EQ(out.update->ranges[0].bytes, protocol::Bytes(4, std::byte{2}));
  assembler.add_marker(marker(1, {0}));  // a replay of what is applied
  out = assembler.drain();
  EXPECT_FALSE(out.update);
  EXPECT_FALSE(out.lost);
}

}  // namespace
}  // namespace aquapool::client::dds
