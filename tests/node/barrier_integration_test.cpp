// Barrier mode with real processes: aquapoold and two aquapool-node processes on
// loopback, one of them slowed on purpose (--extra-draw-ms). What is checked is when
// the frames are shown, from the frame taps — never how fast anything ran.

#include <gtest/gtest.h>
#include <unistd.h>

#include <map>
#include <memory>

#include "client/client.hpp"
#include "node/frame_tap.hpp"
#include "pools/elements.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/process.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool {
namespace {

using namespace std::chrono_literals;

// An aquapool-node in barrier mode for 20 frames, presenting into `tap`.
test::Process start_node(std::uint16_t port, const std::string& name, const std::string& tap, std::uint32_t slot,
                         std::vector<std::string> extra) {
  std::vector<std::string> argv{AQUAPOOL_NODE, "--server", "127.0.0.1:" + std::to_string(port), "--scene",
                                AQUAPOOL_SOURCE_DIR "/scenes/fan.json", "--pipe-pool", "", "--size", "160x120",
                                "--sync", "barrier", "--barrier-members", "2", "--barrier-timeout-ms", "20000",
                                "--frames", "20", "--name", name, "--tap", tap, "--status-slot", std::to_string(slot)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return test::Process({.argv = argv});
}

TEST(BarrierIntegrationTest, NoFrameIsShownBeforeTheSlowestMemberHasDrawnItAndAllShowItTogether) {
  // A present lead far longer than a release takes to reach a node, even on a loaded
  // host under a sanitizer: a node that received the release after the present time
  // would show the frame late, alone, and that is the lead's business, not this test's.
  test::ServerProcess server({.extra_args = {"--barrier-present-lead-ms", "250"}});
  auto o = test::client_options(server.port(), "admin", "barrier-test");
  o.connect_timeout = o.request_timeout = 10s;
  client::Client writer(o);
  const auto fan = writer.allocate("fan", protocol::PoolKind::Data, 1);
  std::vector<float> angle(16, 0.0f);  // one default-sized data element: the first float is the angle
  angle[0] = 30.0f;
  writer.write_element(fan, 0, pools::encode_floats(angle));

  const std::string id = std::to_string(getpid());
  const std::string fast_tap = node::tap_name(id, "fast"), slow_tap = node::tap_name(id, "slow");
  auto fast_node = start_node(server.port(), "fast", fast_tap, 0, {});
  auto slow_node = start_node(server.port(), "slow", slow_tap, 1, {"--extra-draw-ms", "40"});

  // Every frame either node presents, read from the taps while they run; a poll
  // every 5 ms, as the ring holds 250 ms of frames.
  std::map<std::uint64_t, node::FrameInfo> fast, slow;
  std::unique_ptr<node::FrameTapReader> fast_reader, slow_reader;
  const auto collect = [&] {
    try {
      if (!fast_reader) fast_reader = std::make_unique<node::FrameTapReader>(fast_tap);
      if (!slow_reader) slow_reader = std::make_unique<node::FrameTapReader>(slow_tap);
    } catch (const std::runtime_error&) {
      return false;  // not created yet
    }
    for (const auto& info : fast_reader->recent_infos()) fast[info.frame] = info;
    for (const auto& info : slow_reader->recent_infos()) slow[info.frame] = info;
    return fast.size() >= 20 && slow.size() >= 20;
  };
  EXPECT_TRUE(test::eventually("20 frames from each node", collect, {.time = 90s, .interval = 5ms}))
      << fast_node.output() << slow_node.output();
  EXPECT_EQ(fast_node.wait(), 0) << fast_node.output();
  EXPECT_EQ(slow_node.wait(), 0) << slow_node.output();

  std::size_t common = 0;
  for (const auto& [frame, f] : fast) {
    const auto s = slow.find(frame);
    if (s == slow.end() || f.version == 0) continue;
    ++common;
    EXPECT_EQ(f.version, s->second.version) << "frame " << frame;
    EXPECT_GE(f.present_time_ns, s->second.drawn_at_ns) << "frame " << frame << " shown before the slow draw ended";
    EXPECT_GE(s->second.present_time_ns, f.drawn_at_ns) << "frame " << frame;
    // One present time for both, each node converting it with its own clock estimate.
    EXPECT_NEAR(static_cast<double>(f.present_time_ns), static_cast<double>(s->second.present_time_ns), 2e6)
        << "frame " << frame;
  }
  EXPECT_GE(common, 15u) << fast.size() << " and " << slow.size() << " frames seen";
}

}  // namespace
}  // namespace aquapool
