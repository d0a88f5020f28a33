// What the journal rows say a crash of the machine can lose under --fsync never: the
// kernel's write-back bound, read from /proc/sys/vm, with Linux's defaults where a
// file is missing or holds no count.

#include "bench/accuracy/cluster_knobs.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace aquapool::bench::accuracy {
namespace {

TEST(ClusterKnobsTest, WritebackBoundIsExpiryPlusOnePeriod) {
  struct Case {
    std::optional<std::string> expire, writeback;
    double seconds;
  };
  const Case cases[] = {
      {"3000\n", "500\n", 35},
      {"1500", "300", 18},
      {std::nullopt, "300", 33},      // expire missing: 30 s
      {"1500", std::nullopt, 20},     // writeback missing: 5 s
      {"soon", "500", 35},            // not a count
      {"-100", "500", 35},            // not a duration
      {std::nullopt, std::nullopt, 35},
  };
  const auto dir = std::filesystem::temp_directory_path() / ("aqp-writeback-" + std::to_string(::getpid()));
  for (const auto& c : cases) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    if (c.expire) std::ofstream(dir / "dirty_expire_centisecs") << *c.expire;
    if (c.writeback) std::ofstream(dir / "dirty_writeback_centisecs") << *c.writeback;
    EXPECT_DOUBLE_EQ(kernel_writeback_bound_seconds(dir), c.seconds)
        << c.expire.value_or("-") << " " << c.writeback.value_or("-");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aquapool::bench::accuracy
