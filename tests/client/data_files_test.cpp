// Where the binaries find their data files (client/data_files.hpp): from their own
// path, here a test binary in the build tree; or where AQUAPOOL_DATA_DIR says.
#include "client/data_files.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace aquapool::client {
namespace {

// Sets AQUAPOOL_DATA_DIR for one test and restores what was there.
class DataDirOverride {
 public:
  explicit DataDirOverride(const std::string& value) {
    if (const char* old = std::getenv("AQUAPOOL_DATA_DIR")) old_ = old;
    setenv("AQUAPOOL_DATA_DIR", value.c_str(), 1);
  }
  ~DataDirOverride() {
    if (old_) {
      setenv("AQUAPOOL_DATA_DIR", old_->c_str(), 1);
    } else {
      unsetenv("AQUAPOOL_DATA_DIR");
    }
  }

 private:
  std::optional<std::string> old_;
};

TEST(DataFilesTest, ATestBinaryFindsTheBuildTreesCopyAboveIt) {
  if (std::getenv("AQUAPOOL_DATA_DIR")) GTEST_SKIP() << "AQUAPOOL_DATA_DIR is set";
  const auto dir = data_dir();
  EXPECT_EQ(dir.filename(), "aquapool");
  EXPECT_EQ(dir.parent_path().filename(), "share");
  const auto config = data_file("deploy/cyclonedds-loopback.xml");
  EXPECT_TRUE(std::filesystem::is_regular_file(config)) << config;
  EXPECT_TRUE(std::filesystem::is_regular_file(data_file("scenes/fan.json")));
}

TEST(DataFilesTest, TheOverrideIsUsedInstead) {
  const auto dir = std::filesystem::temp_directory_path() / ("aquapool-data-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "deploy");
  std::ofstream(dir / "deploy" / "x.json") << "{}";
  const DataDirOverride override_dir(dir.string());
  EXPECT_EQ(data_dir(), dir);
  EXPECT_EQ(data_file("deploy/x.json"), dir / "deploy" / "x.json");
  std::filesystem::remove_all(dir);
}

TEST(DataFilesTest, AMissingFileIsNamed) {
  try {
    (void)data_file("deploy/no-such-file.xml");
    FAIL() << "a missing data file was found";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("deploy/no-such-file.xml: no such aquapool data file"), std::string::npos)
        << e.what();
  }
}

TEST(DataFilesTest, AnOverrideThatIsNotADirectoryIsNamed) {
  const DataDirOverride override_dir("/nonexistent/aquapool-data");
  try {
    (void)data_dir();
    FAIL() << "a missing AQUAPOOL_DATA_DIR was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("AQUAPOOL_DATA_DIR=/nonexistent/aquapool-data is not a directory"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aquapool::client
