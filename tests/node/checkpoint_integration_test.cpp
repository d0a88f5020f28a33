// Checkpoints with real processes: aquapoold and aquapool-node processes on loopback
// running a quick snow scene. One node writes checkpoints into the server's pool; a
// node started later loads the newest, replays only the ticks since and draws the
// same pixels as the node that simulated from 0; a node of another seed refuses it,
// says which field differed and draws its own snow from 0. Frames are read from the
// frame taps; nothing here depends on how fast anything ran.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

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

// scenes/snow.json with coarse cells and few flakes (fast under sanitizers), written
// where the nodes read it; `seed` makes another simulation of the same scene name.
std::string write_scene(const std::string& file, std::uint32_t seed) {
  std::ifstream in(AQUAPOOL_SOURCE_DIR "/scenes/snow.json");
  auto scene = nlohmann::json::parse(in);
  for (auto& effect : scene["effects"]) {
    if (effect["type"] == "snowfall") {
      effect["flakes"] = 500;
      effect["intensity"] = 20.0;
      effect["seed"] = seed;
    }
    if (effect["type"] == "snow_accumulation") effect["cell_size"] = 0.5;
  }
  const auto path = std::filesystem::path(testing::TempDir()) / (std::to_string(getpid()) + "-" + file);
  std::ofstream(path) << scene.dump();
  return path.string();
}

test::Process start_node(std::uint16_t port, const std::string& name, const std::string& scene,
                         const std::string& tap, std::vector<std::string> extra) {
  std::vector<std::string> argv{AQUAPOOL_NODE, "--server", "127.0.0.1:" + std::to_string(port), "--scene", scene,
                                "--pipe-pool", "", "--size", "160x120", "--fps", "20", "--name", name, "--tap", tap};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return test::Process({.argv = argv});
}

// The newest frame a node presented, once it shows `tick`.
std::optional<node::TappedFrame> frame_at_tick(const std::string& tap, std::uint64_t tick) {
  try {
    node::FrameTapReader reader(tap);
    auto frame = reader.latest();
    if (frame && frame->info.tick == tick) return frame;
  } catch (const std::runtime_error&) {
  }  // not created yet
  return std::nullopt;
}

void advance(client::Client& writer, const client::PoolHandle& pool, std::uint64_t to) {
  const std::vector<float> element(16, 0.0f);
  while (writer.write_element(pool, 0, pools::encode_floats(element)).version < to) {
  }
}

TEST(CheckpointIntegrationTest, ARestartedNodeLoadsTheNewestCheckpointAndDrawsItsNeighboursPixels) {
  test::ServerProcess server;
  auto o = test::client_options(server.port(), "admin", "checkpoint-test");
  o.connect_timeout = o.request_timeout = 10s;
  client::Client admin(o);
  const auto snow = admin.allocate("snow", protocol::PoolKind::Data, 1);
  advance(admin, snow, 300);

  const std::string scene = write_scene("snow.json", 1), other_seed = write_scene("snow-seed-7.json", 7);
  const std::string id = std::to_string(getpid());
  const std::string writer_tap = node::tap_name(id, "writer"), late_tap = node::tap_name(id, "late"),
                    other_tap = node::tap_name(id, "other");
  auto writer = start_node(server.port(), "writer", scene, writer_tap, {"--checkpoint-every", "100"});
  writer.wait_for_output("checkpoint of tick 300 written to 'checkpoint.snow'", {.time = 90s});

  // 50 ticks on: the writer draws them, crossing no multiple of 100, so the pool still
  // holds tick 300 and a node started now must replay 300 → 350.
  advance(admin, snow, 350);
  std::optional<node::TappedFrame> neighbour;
  ASSERT_TRUE(test::eventually("the writer at tick 350", [&] { return (neighbour = frame_at_tick(writer_tap, 350)).has_value(); },
                               {.time = 60s, .interval = 20ms}))
      << writer.output();

  auto late = start_node(server.port(), "late", scene, late_tap, {});
  std::optional<node::TappedFrame> restarted;
  ASSERT_TRUE(test::eventually("the late node at tick 350", [&] { return (restarted = frame_at_tick(late_tap, 350)).has_value(); },
                               {.time = 60s, .interval = 20ms}))
      << late.output();
  EXPECT_NE(late.output().find("loaded the checkpoint of tick 300 from 'checkpoint.snow'"), std::string::npos)
      << late.output();
  EXPECT_TRUE(restarted->rgba == neighbour->rgba) << "the node that loaded the checkpoint drew other pixels";

  auto other = start_node(server.port(), "other", other_seed, other_tap, {});
  std::optional<node::TappedFrame> own_snow;
  ASSERT_TRUE(test::eventually("the other seed's node at tick 350", [&] { return (own_snow = frame_at_tick(other_tap, 350)).has_value(); },
                               {.time = 60s, .interval = 20ms}))
      << other.output();
  EXPECT_NE(other.output().find("refused the checkpoint in 'checkpoint.snow': effects[1].seed: the checkpoint has seed 1, "
                                "the scene has 7"),
            std::string::npos)
      << other.output();
  EXPECT_FALSE(own_snow->rgba == neighbour->rgba) << "another seed should fall as other snow";

  EXPECT_EQ(other.stop(), 0) << other.output();
  EXPECT_EQ(late.stop(), 0) << late.output();
  EXPECT_EQ(writer.stop(), 0) << writer.output();
}

}  // namespace
}  // namespace aquapool
