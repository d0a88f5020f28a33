// A real aquapool-console on 127.0.0.1, reading frame taps this test writes as the
// nodes would: its API against a known room, and the ways it refuses to start.

#include <filesystem>
#include <fstream>

#include <boost/asio/ip/tcp.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "node/frame_tap.hpp"
#include "bench/harness/http_client.hpp"
#include "tests/console/wall_room.hpp"
#include "tests/support/process.hpp"

namespace aquapool::test {
namespace {

using bench::harness::http_request;
using nlohmann::json;

// A wall of two 64x32 screens side by side, facing the same way.
const json kWall = console::test::wall_room({"left", "right"}, 2, 64, 32);

class Console {
 public:
  Console(const std::filesystem::path& dir, const std::string& run_id, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {AQUAPOOL_CONSOLE, "--config", (dir / "room.json").string(), "--port", "0",
                                     "--port-file", (dir / "port").string(), "--run-id", run_id};
    argv.insert(argv.end(), extra.begin(), extra.end());
    process_ = std::make_unique<Process>(ProcessOptions{.argv = argv});
    process_->wait_until("the console's port file", [&] { return std::filesystem::exists(dir / "port"); });
    port_ = static_cast<unsigned short>(std::stoi(read_text(dir / "port")));
  }
  unsigned short port() const { return port_; }
  json get_json(const std::string& target) const {
    const auto reply = http_request(port_, "GET", target);
    return json{{"status", reply.status}, {"body", json::parse(reply.body, nullptr, false)}};
  }
  Process& process() { return *process_; }

 private:
  std::unique_ptr<Process> process_;
  unsigned short port_ = 0;
};

// Presents frame `n` of a 64x32 display drawn in one colour, version 100 + n.
void present(node::FrameTapWriter& tap, std::uint64_t n) {
  std::vector<std::uint8_t> rgba(64 * 32 * 4, static_cast<std::uint8_t>(n * 40));
  const auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
  tap.present({.frame = n, .present_time_ns = now, .version = 100 + n, .commit_time_ns = now - 5'000'000}, rgba.data());
}

class ConsoleIntegrationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = make_temp_directory("console-api");
    std::ofstream(dir_ / "room.json") << kWall.dump();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string run_id() const { return "api-" + std::to_string(getpid()); }

  std::filesystem::path dir_;
};

TEST_F(ConsoleIntegrationTest, ApiDescribesAKnownRoom) {
  node::FrameTapWriter left(node::tap_name(run_id(), "left"), 64, 32), right(node::tap_name(run_id(), "right"), 64, 32);
  for (std::uint64_t n = 1; n <= 3; ++n) {
    present(left, n);
    present(right, n);
  }
  // Stale only after ten minutes: this test is about the fields, not the clock.
  Console console(dir_, run_id(), {"--stale-after-ms", "600000"});

  const auto room = console.get_json("/api/room");
  EXPECT_EQ(room["status"], 200);
  EXPECT_EQ(room["body"], kWall);

  json displays;
  ASSERT_TRUE(eventually("both displays read", [&] {
    displays = console.get_json("/api/displays")["body"];
    return displays["displays"].size() == 2 && displays["displays"][1]["frame"] == 3;
  })) << displays.dump(1);
  EXPECT_EQ(displays["columns"], 2);
  EXPECT_EQ(displays["rows"], 1);
  EXPECT_EQ(displays["plan_view"], false);
  const auto& l = displays["displays"][0];
  EXPECT_EQ(l["name"], "left");
  EXPECT_EQ(l["column"], 0);
  EXPECT_EQ(displays["displays"][1]["column"], 1);
  EXPECT_EQ(l["frame"], 3);
  EXPECT_EQ(l["version"], 103);
  EXPECT_EQ(l["stale"], false);
  EXPECT_EQ(l["head_tracked"], false);
  EXPECT_DOUBLE_EQ(l["state_age_ms"].get<double>(), 5.0);
  for (const char* field : {"host", "fps", "sync", "out_of_step", "problem", "present_time_ns", "sensor_age_ms",
                            "sensor_stale"}) {
    EXPECT_TRUE(l.contains(field)) << field;
  }

  const auto jpeg = http_request(console.port(), "GET", "/api/displays/left/frame.jpg");
  EXPECT_EQ(jpeg.status, 200u);
  EXPECT_EQ(jpeg.content_type, "image/jpeg");
  ASSERT_GE(jpeg.body.size(), 3u);
  EXPECT_EQ(jpeg.body.substr(0, 3), "\xFF\xD8\xFF");

  const auto missing = console.get_json("/api/displays/nowhere/frame.jpg");
  EXPECT_EQ(missing["status"], 404);
  EXPECT_EQ(missing["body"]["error"], "no display 'nowhere' in the room");
  EXPECT_EQ(console.get_json("/api/nothing")["status"], 404);
}

TEST_F(ConsoleIntegrationTest, ATapThatVanishesIsReportedAndTheRestServed) {
  node::FrameTapWriter left(node::tap_name(run_id(), "left"), 64, 32);
  auto right = std::make_unique<node::FrameTapWriter>(node::tap_name(run_id(), "right"), 64, 32);
  present(left, 1);
  present(*right, 1);
  Console console(dir_, run_id(), {"--stale-after-ms", "600000"});
  json displays;
  const auto fresh = [&](std::size_t i) { return displays["displays"][i]["stale"] == false; };
  ASSERT_TRUE(eventually("both displays fresh", [&] {
    displays = console.get_json("/api/displays")["body"];
    return fresh(0) && fresh(1);
  })) << displays.dump(1);

  right.reset();  // the node stopped: its tap is gone
  present(left, 2);
  ASSERT_TRUE(eventually("right reported gone, left still served", [&] {
    displays = console.get_json("/api/displays")["body"];
    return displays["displays"][1]["stale"] == true && displays["displays"][0]["frame"] == 2;
  })) << displays.dump(1);
  EXPECT_EQ(displays["displays"][1]["problem"], "frame tap " + node::tap_name(run_id(), "right") + " vanished (its node stopped)");
  EXPECT_TRUE(fresh(0));
  // Its last frame is still there to look at.
  EXPECT_EQ(http_request(console.port(), "GET", "/api/displays/right/frame.jpg").status, 200u);
  EXPECT_EQ(console.get_json("/api/displays/left/frame.jpg")["status"], 200);
}

TEST_F(ConsoleIntegrationTest, BadStartsFailWithClearErrors) {
  // A port this test holds, so that the console finds it in use.
  boost::asio::io_context io;
  boost::asio::ip::tcp::acceptor held(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
  const std::string held_port = std::to_string(held.local_endpoint().port());
  auto no_displays = kWall;
  no_displays.erase("displays");
  std::ofstream(dir_ / "no-displays.json") << no_displays.dump();
  std::ofstream(dir_ / "not-json.json") << "{displays";
  auto bad_pipe = kWall;
  bad_pipe["pipes"][0]["width"] = 0;
  std::ofstream(dir_ / "bad-pipe.json") << bad_pipe.dump();
  const std::string room = (dir_ / "room.json").string();
  const struct {
    std::vector<std::string> args;
    std::string error;
  } cases[] = {
      {{"--config", (dir_ / "no-displays.json").string()}, "no-displays.json: displays: missing"},
      {{"--config", (dir_ / "not-json.json").string()}, "not-json.json: not JSON"},
      {{"--config", (dir_ / "bad-pipe.json").string()}, "bad-pipe.json: pipes[0]: size 0x32 has no pixels"},
      {{"--config", (dir_ / "nowhere.json").string()}, "nowhere.json: cannot read"},
      {{"--config", room, "--port", held_port}, "127.0.0.1:" + held_port + " is in use"},
      {{"--config", room, "--listen", "0.0.0.0"}, "--listen 0.0.0.0 is beyond loopback: give --token-file"},
      {{"--config", room, "--listen", "localhost"}, "--listen wants an IP address, got 'localhost'"},
      {{"--config", room, "--token-file", (dir_ / "no-token").string()}, "no-token"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> argv = {AQUAPOOL_CONSOLE};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    const auto result = run(argv);
    EXPECT_EQ(result.exit_code, 1) << c.error << "\n" << result.output;
    EXPECT_NE(result.output.find("aquapool-console: "), std::string::npos) << result.output;
    EXPECT_NE(result.output.find(c.error), std::string::npos) << c.error << "\n" << result.output;
  }
}

TEST_F(ConsoleIntegrationTest, WithATokenNothingButTheLoginIsShownBeforeLoggingIn) {
  std::ofstream(dir_ / "token") << "secret\n";
  Console console(dir_, run_id(), {"--token-file", (dir_ / "token").string()});
  EXPECT_EQ(console.get_json("/api/displays")["status"], 401);
  EXPECT_EQ(console.get_json("/api/room")["status"], 401);
  EXPECT_EQ(http_request(console.port(), "GET", "/").status, 303u);
  EXPECT_EQ(http_request(console.port(), "GET", "/login").status, 200u);
  EXPECT_EQ(console.get_json("/api/login")["body"]["nonce"].get<std::string>().size(), 64u);
}

}  // namespace
}  // namespace aquapool::test
