// aquapool-ctl as operators run it, against a real aquapoold.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "client/client.hpp"
#include "pools/elements.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/process.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::client {
namespace {

using test::ServerProcess;

const std::string kToken = "ctl-secret";
const std::string kConfig = R"({
  "pools": [{"name": "heads", "kind": "projector", "element_count": 2},
            {"name": "blocks", "kind": "data", "element_count": 3, "element_size": 8}],
  "roles": {"admin": {"read": ["*"], "write": ["*"], "allocate": true}, "node": {"read": ["*"]}}
})";

class CtlIntegrationTest : public ::testing::Test {
 protected:
  ServerProcess server{{.config_json = kConfig, .token = kToken, .extra_args = {}}};
  std::string token_file = (server.directory() / "ctl-token").string();

  void SetUp() override { std::ofstream(token_file) << kToken << '\n'; }

  // aquapool-ctl as `role` with what follows on its command line.
  std::vector<std::string> ctl_argv(const std::string& role, std::vector<std::string> arguments) const {
    arguments.insert(arguments.begin(), {AQUAPOOL_CTL_PATH, "--server", "127.0.0.1:" + std::to_string(server.port()),
                                         "--token-file", token_file, "--role", role});
    return arguments;
  }
  test::RunResult ctl(const std::string& role, std::vector<std::string> arguments) const {
    return test::run(ctl_argv(role, std::move(arguments)));
  }
};

TEST_F(CtlIntegrationTest, ListShowsDeclaredPools) {
  const auto run = ctl("node", {"list"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("heads"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("projector"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("blocks"), std::string::npos) << run.output;
}

TEST_F(CtlIntegrationTest, WriteMergesFieldsAndDumpShowsThem) {
  const auto first = ctl("admin", {"write", "heads", "1", R"({"near": 0.25})"});
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_EQ(first.output, "version 1\n");
  const auto second = ctl("admin", {"write", "heads", "1", R"({"eye": [0, 1.5, 2]})"});
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_EQ(second.output, "version 2\n");
  const auto dump = ctl("node", {"dump", "heads"});
  ASSERT_EQ(dump.exit_code, 0) << dump.output;
  const auto json = nlohmann::json::parse(dump.output);
  EXPECT_EQ(json["version"], 2);
  EXPECT_GT(json["commit_time_ns"].get<std::int64_t>(), 0);
  EXPECT_EQ(json["elements"][1]["eye"], nlohmann::json::parse("[0, 1.5, 2]"));
  // The second write named only the eye: the near plane of the first one stays.
  EXPECT_FLOAT_EQ(json["elements"][1]["near"].get<float>(), 0.25f);
  EXPECT_FLOAT_EQ(json["elements"][0]["near"].get<float>(), 0.0f);
}

TEST_F(CtlIntegrationTest, ErrorsNameTheServersCodeAndExitNonZero) {
  const auto denied = ctl("node", {"write", "blocks", "0", "[1, 2]"});
  EXPECT_NE(denied.exit_code, 0);
  EXPECT_NE(denied.output.find("permission_denied"), std::string::npos) << denied.output;
  const auto unknown = ctl("node", {"dump", "nowhere"});
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("unknown_pool"), std::string::npos) << unknown.output;
}

TEST_F(CtlIntegrationTest, WatchPrintsUpdatesUntilTheCount) {
  auto options = test::client_options(server.port(), "admin");
  options.token = kToken;
  Client client(options);
  const auto blocks = client.attach("blocks");
  test::Process watch({.argv = ctl_argv("node", {"watch", "blocks", "--count", "2", "--seconds", "30"})});
  watch.wait_for_output("\"snapshot\"");
  // One commit at a time, each after the watcher printed the last, so that none is
  // coalesced into another. (The JSON's keys are sorted: "version" comes last.)
  for (float v = 1; v <= 2; ++v) {
    const auto version = client.write_element(blocks, 2, pools::encode_floats(std::vector<float>{v, v})).version;
    watch.wait_for_output("\"version\":" + std::to_string(version) + "}");
  }
  ASSERT_EQ(watch.wait(), 0) << watch.output();
  const auto output = watch.output();
  std::size_t updates = 0;
  std::size_t from = 0;
  while (from < output.size()) {
    const auto end = output.find('\n', from);
    const auto text = output.substr(from, end - from);
    from = end == std::string::npos ? output.size() : end + 1;
    if (text.empty() || text.front() != '{') continue;  // a log line on stderr
    const auto line = nlohmann::json::parse(text);
    if (line.contains("snapshot")) continue;
    ++updates;
    EXPECT_EQ(line["commits"].get<int>(), 1);
    EXPECT_EQ(line["ranges"][0]["first"], 2);
    EXPECT_TRUE(line.contains("latency_ms"));
  }
  EXPECT_EQ(updates, 2u) << output;
}

// Offline: no server is running for these.
TEST(CtlRoomCheckTest, DescribesTheProjectsRoom) {
  const auto run = test::run({AQUAPOOL_CTL_PATH, "room", "check", AQUAPOOL_SOURCE_DIR "/deploy/aqua-room.json"});
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("a room of 5 display(s) on 1 host(s)"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("corner-1 on localhost: 1600x600, 2 channel(s)"), std::string::npos) << run.output;
}

TEST(CtlRoomCheckTest, NamesTheFileAndPathOfAnError) {
  const auto dir = std::filesystem::temp_directory_path() / ("ctl-room-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  auto room = nlohmann::json::parse(test::read_text(AQUAPOOL_SOURCE_DIR "/deploy/aqua-room.json"));
  room["scene"] = AQUAPOOL_SOURCE_DIR "/scenes/fan.json";  // an absolute path stays as it is
  room["pipes"][2]["channels"][1]["projector"] = 9;
  const auto file = dir / "room.json";
  std::ofstream(file) << room.dump();
  const auto run = test::run({AQUAPOOL_CTL_PATH, "room", "check", file.string()});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find(file.string() + ": pipes[2].channels[1].projector: no projector element 9"),
            std::string::npos)
      << run.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aquapool::client
