// Checkpoints of the snow, without GL or sockets: a world restored at tick T holds
// exactly the state of one that stepped from 0 (its next checkpoint is byte for byte
// the same, then and ticks later), a checkpoint of another simulation is refused
// naming what differed, and damaged bytes are refused, never crash, and change nothing.

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/checkpoint.hpp"
#include "render/scene_file.hpp"
#include "render/world.hpp"

namespace aquapool::render {
namespace {

using nlohmann::json;
using Bytes = std::vector<std::byte>;

const std::string kSource = AQUAPOOL_SOURCE_DIR;

json scene_file(const std::string& name) {
  std::ifstream in(kSource + "/scenes/" + name);
  return json::parse(in);
}

// scenes/snow.json with coarse cells, few flakes and a heavy fall (2 mm a tick): the
// road's snow reaches the kerb within the ticks used here, so joins and lifted limits
// are part of what is saved.
json quick_snow() {
  json scene = scene_file("snow.json");
  for (auto& effect : scene["effects"]) {
    if (effect["type"] == "snowfall") {
      effect["flakes"] = 600;
      effect["intensity"] = 4.0;
      effect["seconds_per_tick"] = 0.5;
    }
    if (effect["type"] == "snow_accumulation") effect["cell_size"] = 0.5;
  }
  return scene;
}

json& snowfall_of(json& scene) {
  for (auto& effect : scene["effects"]) {
    if (effect["type"] == "snowfall") return effect;
  }
  throw std::logic_error("no snowfall");
}

World world_at(const json& scene, std::uint64_t tick) {
  World world(parse_scene(scene));
  world.step({.tick = tick, .data = {}});
  return world;
}

TEST(CheckpointTest, OnlyTheSnowfallKeepsStateAcrossTicks) {
  EXPECT_TRUE(World(parse_scene(scene_file("snow.json"))).has_checkpoint_state());
  for (const char* name : {"fan.json", "droplet.json", "snow-preset.json"}) {
    EXPECT_FALSE(World(parse_scene(scene_file(name))).has_checkpoint_state()) << name;
  }
}

TEST(CheckpointTest, ARestoredWorldHoldsTheStateOfOneThatSteppedFromZero) {
  const World at_600 = world_at(quick_snow(), 600);
  const Bytes saved = at_600.save_checkpoint();

  World restored(parse_scene(quick_snow()));
  EXPECT_EQ(restored.restore_checkpoint(saved), 600u);
  EXPECT_EQ(restored.tick(), 600u);
  EXPECT_EQ(restored.save_checkpoint(), saved);

  // And stays so: 400 ticks on from the checkpoint against 1000 from 0.
  restored.step({.tick = 1000, .data = {}});
  EXPECT_EQ(restored.save_checkpoint(), world_at(quick_snow(), 1000).save_checkpoint());
}

TEST(CheckpointTest, TheRealSceneRoundTripsAndItsCheckpointIsSmall) {
  const World world = world_at(scene_file("snow.json"), 300);
  const Bytes saved = world.save_checkpoint();
  // 4,628 points × 8 bytes plus about 4,000 flakes × 16: well inside a pool (1 MiB).
  EXPECT_LT(saved.size(), 200'000u);
  World restored(parse_scene(scene_file("snow.json")));
  restored.restore_checkpoint(saved);
  restored.step({.tick = 400, .data = {}});
  EXPECT_EQ(restored.save_checkpoint(), world_at(scene_file("snow.json"), 400).save_checkpoint());
}

// A refused checkpoint changes nothing: the world's own checkpoint is as before.
void expect_refused(World& world, const Bytes& bytes, const std::string& field, const std::vector<std::string>& words) {
  const Bytes before = world.save_checkpoint();
  try {
    world.restore_checkpoint(bytes);
    ADD_FAILURE() << "accepted; expected a refusal naming " << field;
  } catch (const CheckpointError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    for (const auto& word : words) EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
  }
  EXPECT_EQ(world.save_checkpoint(), before) << field;
}

TEST(CheckpointTest, ACheckpointOfAnotherSimulationIsRefusedNamingWhatDiffered) {
  const Bytes saved = world_at(quick_snow(), 300).save_checkpoint();
  struct Case {
    std::string name;
    std::function<void(json&)> change;  // the scene of the node that loads it
    std::string field;
    std::vector<std::string> words;
  };
  const std::vector<Case> cases = {
      {"another scene", [](json& s) { s["name"] = "blizzard"; }, "scene", {"\"snow\"", "\"blizzard\""}},
      {"another seed", [](json& s) { snowfall_of(s)["seed"] = 7; }, "effects[1].seed", {"seed 1", "has 7"}},
      {"another intensity", [](json& s) { snowfall_of(s)["intensity"] = 4.5; }, "parameters", {"scene file changed"}},
      {"another street", [](json& s) { s["objects"][0]["kerb_height"] = 0.2; }, "parameters", {"hash to"}},
      {"no snowfall", [](json& s) { s["effects"].erase(1); }, "effects", {"effects[1] snowfall", "none"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    json scene = quick_snow();
    c.change(scene);
    World world(parse_scene(scene));
    expect_refused(world, saved, c.field, c.words);
  }
}

TEST(CheckpointTest, ACheckpointOfAnotherFormatIsRefusedNamingBoth) {
  Bytes saved = world_at(quick_snow(), 50).save_checkpoint();
  saved[4] = std::byte{2};  // the format, outside the checksummed body
  World world(parse_scene(quick_snow()));
  expect_refused(world, saved, "format", {"format 2", "reads format 1"});
}

TEST(CheckpointTest, DamagedBytesAreRefusedAndNeverCrash) {
  const Bytes saved = world_at(quick_snow(), 300).save_checkpoint();
  World world(parse_scene(quick_snow()));

  expect_refused(world, {}, "empty", {"no checkpoint"});
  expect_refused(world, Bytes(4096), "empty", {"4096 zero bytes"});
  Bytes not_one = saved;
  not_one[0] = std::byte{'X'};
  expect_refused(world, not_one, "magic", {"AQCK"});

  // Cut at every length through the header and a stride through the body.
  for (std::size_t length = 1; length < saved.size(); length += length < 64 ? 1 : 97) {
    SCOPED_TRACE(length);
    const Bytes cut(saved.begin(), saved.begin() + static_cast<std::ptrdiff_t>(length));
    EXPECT_THROW(world.restore_checkpoint(cut), CheckpointError);
  }
  expect_refused(world, Bytes(saved.begin(), saved.end() - 1), "length", {"truncated"});

  // A flipped bit anywhere in the body fails the checksum.
  for (std::size_t at = 16; at < saved.size(); at += 89) {
    SCOPED_TRACE(at);
    Bytes flipped = saved;
    flipped[at] ^= std::byte{0x10};
    EXPECT_THROW(world.restore_checkpoint(flipped), CheckpointError);
  }
  Bytes flipped = saved;
  flipped[saved.size() / 2] ^= std::byte{1};
  expect_refused(world, flipped, "checksum", {"corrupt"});
  EXPECT_EQ(world.tick(), 0u);

  // Zeros after the body are how a pool holds a checkpoint: accepted.
  Bytes padded = saved;
  padded.resize(saved.size() + 5000);
  EXPECT_EQ(world.restore_checkpoint(padded), 300u);
}

// Bytes whose frame and checksum are right but whose snow is not: the decoder names
// the value, under the effect's path, before anything is changed.
Bytes with_state_patched(const Bytes& saved, const std::function<void(Bytes&)>& patch) {
  Checkpoint c = decode_checkpoint(saved);
  patch(c.sections.at(0).state);
  return encode_checkpoint(c);
}

void put_f32(Bytes& b, std::size_t at, float v) { std::memcpy(b.data() + at, &v, 4); }
std::uint32_t get_u32(const Bytes& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

TEST(CheckpointTest, BadValuesInAWellFormedCheckpointAreRefusedNamingTheValue) {
  const Bytes saved = world_at(quick_snow(), 300).save_checkpoint();
  // The state's layout (render/snow/snow_state.hpp): 3 × u64, the flake count, the flakes,
  // the cover count, then cover 0's columns, rows, depths and limits.
  const Bytes state = decode_checkpoint(saved).sections.at(0).state;
  const std::uint32_t flakes = get_u32(state, 24);
  ASSERT_GT(flakes, 0u);
  const std::size_t cover0 = 28 + 16 * std::size_t{flakes} + 4;
  const std::size_t points0 = std::size_t{get_u32(state, cover0)} * get_u32(state, cover0 + 4);
  const std::size_t depth0 = cover0 + 8, limit0 = depth0 + 4 * points0;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  struct Case {
    std::string name;
    std::function<void(Bytes&)> patch;
    std::string field;
    std::string words;
  };
  const std::vector<Case> cases = {
      {"a flake not finite", [&](Bytes& b) { put_f32(b, 28 + 16 + 4, nan); }, "effects[1].flakes[1]", "not finite"},
      {"a negative depth", [&](Bytes& b) { put_f32(b, depth0 + 4 * 5, -0.5f); }, "effects[1].covers[0].depth[5]",
       "below"},
      {"a depth over its limit", [&](Bytes& b) { put_f32(b, depth0 + 4 * 7, 0.99f); put_f32(b, limit0 + 4 * 7, 0.5f); },
       "effects[1].covers[0].depth[7]", "its limit"},
      {"a limit over the maximum", [&](Bytes& b) { put_f32(b, limit0, 3.0f); }, "effects[1].covers[0].limit[0]",
       "maximum"},
      {"another cover shape", [&](Bytes& b) { b[cover0] = std::byte{3}; }, "effects[1].covers[0]", "points"},
      {"a joined flag of 2", [&](Bytes& b) { b[b.size() - 1] = std::byte{2}; }, "effects[1].kerbs[", "neither 0 nor 1"},
      {"more flakes than bytes", [&](Bytes& b) { b[27] = std::byte{0x7f}; }, "effects[1].flakes", "cut short"},
      {"bytes after the state", [&](Bytes& b) { b.push_back(std::byte{0}); }, "effects[1].end", "after the last kerb"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    World world(parse_scene(quick_snow()));
    const Bytes before = world.save_checkpoint();
    try {
      world.restore_checkpoint(with_state_patched(saved, c.patch));
      ADD_FAILURE() << "accepted";
    } catch (const CheckpointError& e) {
      EXPECT_EQ(e.field().rfind(c.field, 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
    }
    EXPECT_EQ(world.save_checkpoint(), before);
  }
}

}  // namespace
}  // namespace aquapool::render
