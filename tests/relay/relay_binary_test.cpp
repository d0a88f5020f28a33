// aquapool-relay as a process: bad input is refused with exit status 1 and a
// message naming what was wrong; a good run stops by itself after --seconds.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include <unistd.h>

#include "tests/support/process.hpp"

namespace {

aquapool::test::RunResult run_relay(std::vector<std::string> args) {
  args.insert(args.begin(), AQUAPOOL_RELAY_PATH);
  return aquapool::test::run(std::move(args));
}

std::string write_script(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(RelayBinaryIntegrationTest, BadInputExitsOneNamingWhatWasWrong) {
  const auto bad_script = write_script("bad.txt", "0 delay 10\n1000 dorp 0.5\n");
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"--target", "127.0.0.1:9", "--script", bad_script}, bad_script + ":2: 'dorp' is not a command"},
      {{"--target", "127.0.0.1"}, "--target '127.0.0.1' is not HOST:PORT with a port in 1..65535"},
      {{"--target", "127.0.0.1:70000"}, "--target '127.0.0.1:70000' is not HOST:PORT"},
      {{"--target", "127.0.0.1:9", "--listen", "192.0.2.1"}, "relay cannot listen on 192.0.2.1:0"},
  };
  for (const auto& c : cases) {
    const auto outcome = run_relay(c.args);
    EXPECT_EQ(outcome.exit_code, 1) << c.message << "\n" << outcome.output;
    EXPECT_NE(outcome.output.find(c.message), std::string::npos) << outcome.output;
  }
  std::filesystem::remove(bad_script);
}

TEST(RelayBinaryIntegrationTest, RunsItsScriptAndStopsAfterSeconds) {
  const auto script = write_script("good.txt", "0 delay 5 5\n100 cut\n200 clear\n");
  const auto outcome = run_relay({"--target", "127.0.0.1:9", "--script", script, "--seconds", "0.5"});
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("script at 200 ms: clear"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find("relay stopped:"), std::string::npos) << outcome.output;
  std::filesystem::remove(script);
}

}  // namespace
