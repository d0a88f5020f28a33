#include "server/token_file.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace aquapool::server {
namespace {

std::string error_of(const std::filesystem::path& path) {
  try {
    read_token_file(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

class TokenFileTest : public ::testing::Test {
 protected:
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("aquapool-token-test-" + std::to_string(::getpid()));
  void write(const std::string& content) { std::ofstream(path, std::ios::binary) << content; }
  void TearDown() override { std::filesystem::remove(path); }
};

TEST_F(TokenFileTest, TrailingNewlinesAreNotPartOfTheToken) {
  write("s3cret\n");
  EXPECT_EQ(read_token_file(path), "s3cret");
  write("s3cret\r\n");
  EXPECT_EQ(read_token_file(path), "s3cret");
  write("with space ");
  EXPECT_EQ(read_token_file(path), "with space ");
}

TEST_F(TokenFileTest, EmptyOrMissingFilesAreErrorsNamingTheFile) {
  write("\n");
  EXPECT_EQ(error_of(path), "token file " + path.string() + " is empty");
  EXPECT_EQ(error_of("/nonexistent/token"), "token file /nonexistent/token cannot be opened");
}

}  // namespace
}  // namespace aquapool::server
