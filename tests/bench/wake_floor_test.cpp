#include "bench/latency/wake_floor.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

namespace aquapool::bench::latency {
namespace {

cpu_set_t own_mask() {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  EXPECT_EQ(pthread_getaffinity_np(pthread_self(), sizeof mask, &mask), 0);
  return mask;
}

TEST(WakeFloorTest, SameCpuGivesOneSamplePerRoundAndGivesTheCallersMaskBack) {
  const auto before = own_mask();
  const auto samples = wake_latency_us(WakeCpu::Same, 20, 1000);
  ASSERT_TRUE(samples.has_value()) << "pinning to the first allowed CPU should work";
  ASSERT_EQ(samples->size(), 20u);
  for (const double us : *samples) EXPECT_GE(us, 0.0);
  const auto after = own_mask();
  EXPECT_TRUE(CPU_EQUAL(&before, &after)) << "the caller's thread must get its CPU mask back";
}

TEST(WakeFloorTest, OtherCpuNeedsTwoAllowedCpus) {
  const auto before = own_mask();
  const auto samples = wake_latency_us(WakeCpu::Other, 20, 1000);
  if (CPU_COUNT(&before) < 2) {
    EXPECT_FALSE(samples.has_value());
  } else {
    ASSERT_TRUE(samples.has_value());
    EXPECT_EQ(samples->size(), 20u);
  }
  const auto after = own_mask();
  EXPECT_TRUE(CPU_EQUAL(&before, &after));
}

}  // namespace
}  // namespace aquapool::bench::latency
