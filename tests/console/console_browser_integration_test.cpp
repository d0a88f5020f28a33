// The console as an operator sees it: the AQUA room brought up by `aquapool-bench
// cluster --console-port`, its page in headless Chromium, read through the DOM.

#include <signal.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "bench/harness/headless_browser.hpp"
#include "protocol/auth_proof.hpp"
#include "tests/console/wall_room.hpp"
#include "tests/support/process.hpp"

namespace aquapool::test {
namespace {

using bench::harness::HeadlessBrowser;

// Every display tile as the page shows it.
constexpr const char* kTiles = R"js(
  Array.from(document.querySelectorAll(".display")).map((e) => ({
    name: e.dataset.name,
    first: Number(e.dataset.firstFrame ?? -1),
    frame: Number(e.dataset.frame ?? -1),
    images: Number(e.dataset.images),
    stale: e.dataset.stale === "true",
    loaded: e.querySelector("img").naturalWidth > 0,
  })))js";

template <typename Bytes>
std::string hex(const Bytes& bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (const auto b : bytes) {
    out += kDigits[b >> 4];
    out += kDigits[b & 15];
  }
  return out;
}

// The pid of the node that writes `tap` (the bench started it; the test only knows its arguments).
pid_t node_writing(const std::string& tap) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    std::ifstream in(entry.path() / "cmdline");
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find("aquapool-node") != std::string::npos && cmdline.find(std::string("--tap") + '\0' + tap + '\0') != std::string::npos) {
      return static_cast<pid_t>(std::stoi(entry.path().filename().string()));
    }
  }
  return -1;
}

TEST(ConsoleBrowserIntegrationTest, TheAquaRoomMovesLiveAndAStoppedNodeTurnsStale) {
  if (!HeadlessBrowser::installed()) GTEST_SKIP() << HeadlessBrowser::kMissing << ": skipped";
  const auto out = make_temp_directory("console-cluster");
  const std::string run_id = "browser-" + std::to_string(getpid());
  Process bench({.argv = {AQUAPOOL_BENCH, "cluster", "--config", std::string(AQUAPOOL_SOURCE_DIR) + "/deploy/aqua-room.json",
                          "--console-port", "0", "--run-id", run_id, "--fps", "10", "--out", out.string()}});
  bench.wait_for_output("/ to see the displays live");
  // "aquapool-console: open http://127.0.0.1:PORT/ to see the displays live"
  const std::string output = bench.output();
  const auto from = output.find("http://127.0.0.1:");
  ASSERT_NE(from, std::string::npos) << output;
  const std::string url = output.substr(from, output.find('/', from + std::string("http://").size()) + 1 - from);

  HeadlessBrowser browser(url, "1280x900", out);
  nlohmann::json tiles;
  const auto all_live = [&] {
    tiles = browser.evaluate(kTiles);
    return tiles.size() == 5 && std::all_of(tiles.begin(), tiles.end(), [](const auto& t) {
             return t["frame"] > t["first"] && t["images"] >= 2 && !t["stale"] && t["loaded"];
           });
  };
  ASSERT_TRUE(eventually("five live images whose frame numbers advance", all_live)) << tiles.dump(1);
  std::vector<std::string> names;
  for (const auto& t : tiles) names.push_back(t["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"table", "corner-1", "corner-2", "corner-3", "corner-4"}));

  // Nothing the page loaded came from anywhere but the console.
  const auto resources = browser.evaluate(
      "[location.href, ...performance.getEntriesByType('resource').map((e) => e.name)]");
  for (const auto& r : resources) EXPECT_EQ(r.get<std::string>().rfind(url, 0), 0u) << r;
  browser.screenshot("console-browser-test.png");
  std::cout << "the page: " << std::filesystem::absolute("console-browser-test.png").string() << "\n";

  const pid_t corner_2 = node_writing("aquapool-" + run_id + "-corner-2");
  ASSERT_GT(corner_2, 0) << "no aquapool-node writes corner-2's tap";
  ::kill(corner_2, SIGTERM);
  const auto corner_2_stale = [&] {
    tiles = browser.evaluate(kTiles);
    return tiles.size() == 5 && std::all_of(tiles.begin(), tiles.end(), [](const auto& t) {
             return t["stale"] == (t["name"] == "corner-2");
           });
  };
  EXPECT_TRUE(eventually("corner-2 stale on the page, the other four not", corner_2_stale)) << tiles.dump(1);
  browser.screenshot("console-browser-test-stale.png");
  // SIGTERM: the bench stops its nodes itself, so they remove their taps.
  EXPECT_EQ(bench.stop(std::chrono::seconds(30)), 0) << bench.output();
  for (const auto& name : names) EXPECT_FALSE(std::filesystem::exists("/dev/shm/aquapool-" + run_id + "-" + name)) << name;
  std::filesystem::remove_all(out);
}

// The login page's own SHA-256 and HMAC make the same proof as the handshake's.
TEST(ConsoleBrowserIntegrationTest, TheLoginPageSignsAsTheHandshakeDoes) {
  if (!HeadlessBrowser::installed()) GTEST_SKIP() << HeadlessBrowser::kMissing << ": skipped";
  const auto dir = make_temp_directory("console-login");
  std::ofstream(dir / "token") << "a room's token\n";
  std::ofstream(dir / "room.json") << console::test::wall_room({"left"}, 1, 64, 32).dump();
  Process console({.argv = {AQUAPOOL_CONSOLE, "--config", (dir / "room.json").string(), "--port", "0", "--port-file",
                            (dir / "port").string(), "--token-file", (dir / "token").string()}});
  console.wait_until("the console's port file", [&] { return std::filesystem::exists(dir / "port"); });
  const std::string port = read_text(dir / "port").substr(0, read_text(dir / "port").find('\n'));
  HeadlessBrowser browser("http://127.0.0.1:" + port + "/login", "800x600", dir);
  ASSERT_TRUE(eventually("the login page", [&] { return browser.evaluate("typeof proof") == "function"; }));

  protocol::Nonce server{}, client{};
  for (std::size_t i = 0; i < server.size(); ++i) {
    server[i] = static_cast<std::uint8_t>(i * 7 + 1);
    client[i] = static_cast<std::uint8_t>(255 - i * 3);
  }
  const auto expected = protocol::client_proof("a room's token", server, client, "console", "viewer");
  const auto signed_by_page = browser.evaluate("hex(proof(\"a room's token\", unhex('" + hex(server) + "'), unhex('" +
                                               hex(client) + "')))");
  EXPECT_EQ(signed_by_page, hex(expected));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aquapool::test
