// The tracker feeds and a head-tracked render node as real processes on loopback: a
// replay and UDP datagrams reach the sensor pool through aquapoold, malformed input is
// counted, and a node whose sensor falls silent keeps the last pose and says so.

#include <gtest/gtest.h>
#include <unistd.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <filesystem>
#include <fstream>

#include "client/client.hpp"
#include "node/frame_tap.hpp"
#include "node/head_tracking.hpp"
#include "pools/element_json.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/process.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool {
namespace {

using namespace std::chrono_literals;
using test::eventually;

class TrackerIntegrationTest : public ::testing::Test {
 protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("aquapool-tracker-" + std::to_string(getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }

  static client::Client connect(std::uint16_t port, const std::string& role = "admin") {
    return client::Client(test::client_options(port, role, "tracker-test"));
  }
  static std::vector<pools::SensorElement> sensors(client::Client& c) {
    const auto pool = c.attach("sensors");
    c.subscribe(pool);
    auto reader = c.reader(pool);
    const auto& state = reader.acquire();
    std::vector<pools::SensorElement> out;
    for (std::uint32_t i = 0; i < state.element_count(); ++i) out.push_back(pools::decode_sensor(state.element(i)));
    return out;
  }
  static std::string server_address(const test::ServerProcess& server) {
    return "127.0.0.1:" + std::to_string(server.port());
  }
};

TEST_F(TrackerIntegrationTest, AReplayWritesTheRecordedPosesAndCountsMalformedLines) {
  test::ServerProcess server;
  std::ofstream(dir / "track.csv") << "time_s,sensor,x,y,z,qx,qy,qz,qw,buttons\n"
                                      "0.00,0,0.1,1.6,0.5,0,0,0,1,0\n"
                                      "0.01,1,-0.4,1.7,0.2,0,0.70710678,0,0.70710678,2\n"
                                      "0.02,0,nan,1.6,0.5,0,0,0,1,0\n"
                                      "0.03,0,0.2,1.6,0.5,0,0,0,1,1\n";
  const auto replay = test::run({AQUAPOOL_TRACKER, "--server", server_address(server), "--sensors", "2", "replay",
                                 (dir / "track.csv").string()});
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  const std::string& output = replay.output;
  EXPECT_NE(output.find("3 samples written, 1 malformed"), std::string::npos) << output;
  EXPECT_NE(output.find("track.csv:4: sensor position is not finite"), std::string::npos) << output;

  auto c = connect(server.port());
  const auto s = sensors(c);
  const auto &s0 = s.at(0), &s1 = s.at(1);
  EXPECT_EQ(s0.position, (pools::Vec3{0.2f, 1.6f, 0.5f}));
  EXPECT_EQ(s0.buttons, 1u);
  EXPECT_EQ(s1.position, (pools::Vec3{-0.4f, 1.7f, 0.2f}));
  EXPECT_NEAR(s1.orientation[1], 0.70710678f, 1e-6f);
  EXPECT_GT(s0.timestamp_ns, s1.timestamp_ns);  // stamped when written, in order
}

TEST_F(TrackerIntegrationTest, UdpDatagramsReachTheSensorPoolAndGarbageIsCounted) {
  test::ServerProcess server;
  const auto port_file = dir / "udp.port";
  test::Process tracker({.argv = {AQUAPOOL_TRACKER, "--server", server_address(server), "--sensors", "2", "udp",
                                  "--port", "0", "--port-file", port_file.string()}});
  std::uint16_t port = 0;
  tracker.wait_until("the tracker to bind its UDP port", [&] {
    std::ifstream in(port_file);
    return static_cast<bool>(in >> port);
  });

  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  // The one good sample comes last: once it is in the pool, the tracker has read the
  // datagrams before it (one socket, in order, on one thread).
  for (const std::string& datagram : {std::string(4000, '\xff'), std::string("7.6,0,-1,0.5,2,0,0,0,0\n"),
                                     std::string("7.5,0,bad\n7.5,1,1,2,3,0,0,0,1,0\n")}) {
    sendto(fd, datagram.data(), datagram.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  }
  close(fd);
  auto c = connect(server.port());
  const auto pool = c.attach("sensors");
  c.subscribe(pool);
  auto reader = c.reader(pool);
  const auto sensor = [&](std::uint32_t i) { return pools::decode_sensor(reader.acquire().element(i)); };
  ASSERT_TRUE(eventually("sensor 1 to hold the datagram's position",
                         [&] { return sensor(1).position == pools::Vec3{1, 2, 3}; }));
  ASSERT_EQ(tracker.stop(), 0) << tracker.output();  // SIGTERM: the tracker's way to end a UDP feed
  EXPECT_NE(tracker.output().find("1 samples written, 3 malformed"), std::string::npos) << tracker.output();
  EXPECT_EQ(sensor(0).timestamp_ns, 0);  // never written: every line for it was bad
}

TEST_F(TrackerIntegrationTest, ANodeWhoseSensorFallsSilentHoldsTheLastPoseAndSaysItIsStale) {
  test::ServerProcess server({.config_json = R"({"pools": [
      {"name": "projectors", "kind": "projector", "element_count": 2},
      {"name": "pipes", "kind": "pipe", "element_count": 1},
      {"name": "sensors", "kind": "sensor", "element_count": 1},
      {"name": "fan", "kind": "data", "element_count": 1, "element_size": 64}]})"});
  auto admin = connect(server.port());
  const auto projectors = admin.attach("projectors");
  const protocol::Bytes zero(pools::kProjectorElementSize, std::byte{0});
  // Display 0 shows projector 0 (bound to sensor 0) on the left, projector 1 (unbound) on the right.
  const auto screen = R"({"lower_left": [-1, -0.75, 0], "lower_right": [1, -0.75, 0], "upper_left": [-1, 0.75, 0],
                          "eye": [0, 0, 2], "near": 0.1, "far": 50, "eye_separation": 0.06})"_json;
  auto bound = screen;
  bound["sensor"] = 0;
  bound["head_to_eye"] = {0, -0.1, 0};
  admin.write(projectors, {{0, 1, pools::element_from_json(protocol::PoolKind::Projector, bound, zero)},
                           {1, 1, pools::element_from_json(protocol::PoolKind::Projector, screen, zero)}});
  const auto pipe = R"({"width": 128, "height": 48, "channels": [
      {"viewport": [0, 0, 64, 48], "eye": "mono", "projector": 0},
      {"viewport": [64, 0, 64, 48], "eye": "mono", "projector": 1}]})"_json;
  admin.write(admin.attach("pipes"), {{0, 1, pools::element_from_json(protocol::PoolKind::Pipe, pipe,
                                                                       protocol::Bytes(pools::kPipeElementSize))}});
  pools::SensorElement head;
  head.timestamp_ns = admin.server_now_ns();
  head.position = {0.3f, 0.4f, 1.5f};
  admin.write_element(admin.attach("sensors"), 0, pools::encode(head), head.timestamp_ns);

  const std::string tap = "aquapool-tracking-test-" + std::to_string(getpid());
  test::Process node({.argv = {AQUAPOOL_NODE, "--server", server_address(server), "--scene",
                               AQUAPOOL_SOURCE_DIR "/scenes/fan.json", "--fps", "20", "--sensor-stale-ms", "300",
                               "--tap", tap}});
  // A frame past 10 (500 ms at 20 fps, past the 300 ms a sensor may be silent), and
  // the node's word that the sensor is stale: no counter says it.
  std::optional<node::FrameInfo> seen;
  const auto stale_and_past_frame_10 = [&] {
    try {
      node::FrameTapReader reader(tap);
      if (auto frame = reader.latest(); frame && frame->info.frame >= 10) seen = frame->info;
    } catch (const std::runtime_error&) {
      // not presenting yet
    }
    return seen && node.output().find("sensor 0 is stale") != std::string::npos;
  };
  const auto stale = eventually("frame 10 and a stale sensor", stale_and_past_frame_10, {.interval = 10ms});
  ASSERT_EQ(node.stop(), 0) << node.output();
  ASSERT_TRUE(stale) << node.output();
  // The first channel's eye: the sensor's last pose plus head_to_eye, long after it stopped.
  EXPECT_NEAR(seen->eye[0], 0.3f, 1e-6f);
  EXPECT_NEAR(seen->eye[1], 0.3f, 1e-6f);
  EXPECT_NEAR(seen->eye[2], 1.5f, 1e-6f);
  EXPECT_EQ(seen->sensor_time_ns, head.timestamp_ns);
}

TEST_F(TrackerIntegrationTest, AnUntrackedRoomDoesNotSubscribeToTheSensorPool) {
  test::ServerProcess server({.config_json = R"({"pools": [{"name": "sensors", "kind": "sensor", "element_count": 1}]})"});
  auto c = connect(server.port(), "node");
  pools::ProjectorElement projector;
  const std::vector<pools::ProjectorElement> unbound{projector};
  node::HeadTracking untracked(c, {}, unbound);
  EXPECT_FALSE(untracked.active());
  EXPECT_EQ(untracked.newest(), nullptr);

  projector.sensor = 0;
  const std::vector<pools::ProjectorElement> bound{projector};
  node::HeadTracking tracked(c, {}, bound);
  EXPECT_TRUE(tracked.active());
  ASSERT_TRUE(eventually("the sensor subscription's snapshot", [&] { return tracked.newest() != nullptr; }));
  EXPECT_EQ(tracked.newest()->sensors.size(), 1u);
}

}  // namespace
}  // namespace aquapool
