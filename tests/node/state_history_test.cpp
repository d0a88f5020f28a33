#include "node/state_history.hpp"

#include <gtest/gtest.h>

namespace aquapool::node {
namespace {

PoolVersionPtr version(std::uint64_t v, std::int64_t stamp) {
  auto p = std::make_shared<PoolVersion>();
  p->version = v;
  p->present_at_ns = stamp;
  p->elements = {{static_cast<float>(v)}};
  return p;
}

TEST(StateHistoryTest, EmptyHistoryHasNothingToDraw) {
  StateHistory h;
  EXPECT_EQ(h.newest(), nullptr);
  EXPECT_EQ(h.newest_stamped_before(1000), nullptr);
  EXPECT_EQ(h.at_version(5), nullptr);
}

TEST(StateHistoryTest, LockedModeDrawsTheNewestVersionStampedAtOrBeforeTheTime) {
  StateHistory h;
  for (std::uint64_t v = 1; v <= 5; ++v) h.push(version(v, static_cast<std::int64_t>(v) * 100));
  EXPECT_EQ(h.newest()->version, 5u);
  EXPECT_EQ(h.newest_stamped_before(99), nullptr);
  EXPECT_EQ(h.newest_stamped_before(100)->version, 1u);
  EXPECT_EQ(h.newest_stamped_before(350)->version, 3u);
  EXPECT_EQ(h.newest_stamped_before(10'000)->version, 5u);
}

TEST(StateHistoryTest, BarrierModeDrawsTheNewestVersionNotAfterTheReleasedOne) {
  StateHistory h;
  h.push(version(2, 0));
  h.push(version(5, 0));
  EXPECT_EQ(h.at_version(4)->version, 2u);
  EXPECT_EQ(h.at_version(5)->version, 5u);
  EXPECT_EQ(h.at_version(1), nullptr);
}

TEST(StateHistoryTest, StaleVersionsAreIgnoredAndCapacityIsBounded) {
  StateHistory h(3);
  for (std::uint64_t v = 10; v <= 15; ++v) h.push(version(v, 0));
  h.push(version(14, 0));  // a duplicate from a resubscribe
  EXPECT_EQ(h.newest()->version, 15u);
  EXPECT_EQ(h.at_version(13)->version, 13u);
  EXPECT_EQ(h.at_version(12), nullptr) << "only the last three versions are kept";
}

TEST(StateHistoryTest, AServerThatLostItsStateStartsTheHistoryOver) {
  StateHistory h;
  h.push(version(40, 0));
  h.push(version(41, 0));
  h.push(version(1, 0));  // a restarted server without journal numbers from 1 again
  EXPECT_EQ(h.newest()->version, 1u);
  EXPECT_EQ(h.at_version(41)->version, 1u);
}

}  // namespace
}  // namespace aquapool::node
