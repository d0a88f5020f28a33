// A process's log as the agent keeps it (agent/process_log.hpp): bounded and rotated.
#include "agent/process_log.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace aquapool::agent {
namespace {

class ProcessLogTest : public testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_ =
      std::filesystem::temp_directory_path() / ("aquapool-log-" + std::to_string(getpid()) + "-" +
                                                testing::UnitTest::GetInstance()->current_test_info()->name());
};

TEST_F(ProcessLogTest, KeepsAtMostTwiceItsLimitOnDisk) {
  ProcessLog log(dir_, "node", 1000);
  for (int i = 0; i < 1000; ++i) log.append("0123456789\n");  // 11,000 bytes
  EXPECT_LE(std::filesystem::file_size(dir_ / "node.log"), 1000u);
  EXPECT_LE(std::filesystem::file_size(dir_ / "node.log.1"), 1000u);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "node.log.2"));
}

TEST_F(ProcessLogTest, TheTailIsTheNewestOutputAcrossTheRotation) {
  ProcessLog log(dir_, "node", 10);
  log.append("abcdefghij");  // fills the first file
  log.append("KLMNO");       // rotates, then the new file
  EXPECT_EQ(log.tail(8), "hijKLMNO");
  EXPECT_EQ(log.tail(100), "abcdefghijKLMNO");
}

TEST_F(ProcessLogTest, ALogGoesOnWhereAnEarlierAgentLeftIt) {
  {
    ProcessLog log(dir_, "node", 100);
    log.append("first run\n");
  }
  ProcessLog log(dir_, "node", 100);
  log.append("second run\n");
  EXPECT_EQ(log.tail(100), "first run\nsecond run\n");
}

}  // namespace
}  // namespace aquapool::agent
