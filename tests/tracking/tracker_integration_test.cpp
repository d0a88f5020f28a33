// The tracker feeds and a head-tracked render node as real processes on loopback: a
// replay and UDP datagrams reach the sensor pool through aquapoold, malformed input is
// counted, and a node whose sensor falls silent keeps the last pose and says so.

#include <gtest/gtest.h>
#include <unistd.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "client/client.hpp"
#include "node/frame_tap.hpp"
#include "node/head_tracking.hpp"
#include "pools/element_json.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool {
namespace {

using namespace std::chrono_literals;

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class TrackerIntegrationTest : public ::testing::Test {
 protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("aquapool-tracker-" + std::to_string(getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }

  static client::Client connect(std::uint16_t port, const std::string& role = "admin") {
    client::ClientOptions o;
    o.port = port;
    o.client_name = "tracker-test";
    o.role = role;
    o.connect_timeout = o.request_timeout = 10s;  // hang guards: the machine may be loaded
    return client::Client(o);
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
  // Runs a binary to its end; returns its exit code, output in `log`.
  int run(const std::string& command, const std::filesystem::path& log) const {
    return std::system((command + " > " + log.string() + " 2>&1").c_str());
  }
};

TEST_F(TrackerIntegrationTest, AReplayWritesTheRecordedPosesAndCountsMalformedLines) {
  test::ServerProcess server;
  std::ofstream(dir / "track.csv") << "time_s,sensor,x,y,z,qx,qy,qz,qw,buttons\n"
                                      "0.00,0,0.1,1.6,0.5,0,0,0,1,0\n"
                                      "0.01,1,-0.4,1.7,0.2,0,0.70710678,0,0.70710678,2\n"
                                      "0.02,0,nan,1.6,0.5,0,0,0,1,0\n"
                                      "0.03,0,0.2,1.6,0.5,0,0,0,1,1\n";
  const auto log = dir / "replay.log";
  ASSERT_EQ(run(std::string(AQUAPOOL_TRACKER) + " --server 127.0.0.1:" + std::to_string(server.port()) +
                    " --sensors 2 replay " + (dir / "track.csv").string(), log), 0) << read_file(log);
  const std::string output = read_file(log);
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
  const auto log = dir / "udp.log";
  int code = -1;
  std::thread tracker([&] {
    code = run(std::string(AQUAPOOL_TRACKER) + " --server 127.0.0.1:" + std::to_string(server.port()) +
                   " --sensors 2 --seconds 3 udp --port 0 --port-file " + port_file.string(), log);
  });
  for (int i = 0; i < 200 && read_file(port_file).empty(); ++i) std::this_thread::sleep_for(10ms);
  const std::string port_text = read_file(port_file);
  ASSERT_FALSE(port_text.empty()) << "tracker never bound its port";

  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(std::stoi(port_text)));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  for (const std::string& datagram : {std::string("7.5,1,1,2,3,0,0,0,1,0\n7.5,0,bad\n"), std::string(4000, '\xff'),
                                     std::string("7.6,0,-1,0.5,2,0,0,0,0\n")}) {
    sendto(fd, datagram.data(), datagram.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  }
  close(fd);
  tracker.join();
  ASSERT_EQ(code, 0) << read_file(log);
  const std::string output = read_file(log);
  EXPECT_NE(output.find("1 samples written, 3 malformed"), std::string::npos) << output;
  auto c = connect(server.port());
  const auto s = sensors(c);
  EXPECT_EQ(s.at(1).position, (pools::Vec3{1, 2, 3}));
  EXPECT_EQ(s.at(0).timestamp_ns, 0);  // never written: every line for it was bad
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
  const auto log = dir / "node.log";
  int code = -1;
  std::thread node([&] {
    code = run(std::string(AQUAPOOL_NODE) + " --server 127.0.0.1:" + std::to_string(server.port()) +
                   " --scene " + AQUAPOOL_SOURCE_DIR "/scenes/fan.json --fps 20 --seconds 4 --sensor-stale-ms 300 --tap " +
                   tap, log);
  });
  std::optional<node::FrameInfo> seen;
  for (int i = 0; i < 1000 && !seen; ++i) {  // hang guard only: the loop ends at the first frame past 10
    std::this_thread::sleep_for(10ms);
    try {
      node::FrameTapReader reader(tap);
      if (auto frame = reader.latest(); frame && frame->info.frame >= 10) seen = frame->info;  // past 300 ms silent
    } catch (const std::runtime_error&) {
      // not presenting yet
    }
  }
  node.join();
  ASSERT_EQ(code, 0) << read_file(log);
  ASSERT_TRUE(seen) << read_file(log);
  // The first channel's eye: the sensor's last pose plus head_to_eye, long after it stopped.
  EXPECT_NEAR(seen->eye[0], 0.3f, 1e-6f);
  EXPECT_NEAR(seen->eye[1], 0.3f, 1e-6f);
  EXPECT_NEAR(seen->eye[2], 1.5f, 1e-6f);
  EXPECT_EQ(seen->sensor_time_ns, head.timestamp_ns);
  EXPECT_NE(read_file(log).find("sensor 0 is stale"), std::string::npos) << read_file(log);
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
  for (int i = 0; i < 500 && !tracked.newest(); ++i) std::this_thread::sleep_for(10ms);  // hang guard
  ASSERT_NE(tracked.newest(), nullptr);  // the subscription's snapshot
  EXPECT_EQ(tracked.newest()->sensors.size(), 1u);
}

}  // namespace
}  // namespace aquapool
