#include "render/effects/droplet_flow.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "render/effect_registry.hpp"
#include "render/error.hpp"
#include "render/object_registry.hpp"
#include "render/objects/bump_surface.hpp"
#include "render/scene_file.hpp"
#include "render/world.hpp"

namespace aquapool::render {
namespace {

using nlohmann::json;

const std::filesystem::path kSourceDir = AQUAPOOL_SOURCE_DIR;

// The parts World builds for a scene, kept so a test can look inside them.
struct Parts {
  Scene scene;
  std::vector<std::unique_ptr<SceneObject>> objects;
  std::vector<std::unique_ptr<Effect>> effects;

  explicit Parts(Scene s) : scene(std::move(s)) {
    for (const auto& spec : scene.objects) objects.push_back(builtin_objects().create(spec, scene));
    for (const auto& spec : scene.effects) effects.push_back(builtin_effects().create(spec, scene));
    const WorldParts parts{.objects = objects, .effects = effects};
    for (const auto& e : effects) e->connect(parts);
  }
  BumpSurface& surface() { return *dynamic_cast<BumpSurface*>(objects.at(0).get()); }
  DropletFlow& flow() { return *WorldParts{.objects = objects, .effects = effects}.effects_of_type<DropletFlow>().at(0); }
};

json droplet_scene_json() {
  std::ifstream in(kSourceDir / "scenes" / "droplet.json");
  return json::parse(in);
}

Scene scene_with_effects(const json& effects) {
  json j = droplet_scene_json();
  j["effects"] = effects;
  return parse_scene(j);
}

std::string error_of(const json& j) {
  try {
    World world(parse_scene(j));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(DropletEffectsTest, WithoutDropletTrailsNoGlossMapIsAllocatedNorUpdated) {
  Parts parts(scene_with_effects(json::parse(R"([{"type": "droplet_flow"}])")));
  for (std::uint64_t t = 0; t < 120; ++t) parts.flow().step({.tick = t, .data = {}});
  EXPECT_EQ(parts.flow().simulation().wet_map(), nullptr);
  EXPECT_FALSE(parts.surface().has_gloss_map());
  EXPECT_GT(parts.flow().simulation().droplets().size(), 0u);
}

TEST(DropletEffectsTest, DeclaredTrailsAllocateTheGlossMapInEitherOrder) {
  for (const char* effects : {R"([{"type": "droplet_flow"}, {"type": "droplet_trails"}])",
                              R"([{"type": "droplet_trails", "dry_ticks": 90}, {"type": "droplet_flow"}])"}) {
    Parts parts(scene_with_effects(json::parse(effects)));
    for (std::uint64_t t = 0; t < 120; ++t) {
      for (auto& e : parts.effects) e->step({.tick = t, .data = {}});
    }
    ASSERT_NE(parts.flow().simulation().wet_map(), nullptr) << effects;
    EXPECT_TRUE(parts.surface().has_gloss_map());
    EXPECT_EQ(parts.flow().simulation().wet_map()->width(), parts.surface().bumps()->width());
  }
}

TEST(DropletEffectsTest, TheTickComesFromTheDropletPool) {
  World world(load_scene(kSourceDir / "scenes" / "droplet.json"));
  EXPECT_EQ(world.data_pools(), std::vector<std::string>{"droplet"});
}

TEST(DropletEffectsTest, BadParametersAreRejectedNamingTheField) {
  const struct {
    const char* where;  // "effects" or "objects"
    const char* key;
    json value;
    const char* message;
  } cases[] = {
      {"effects", "mass", 0, "effects[0].mass: "},
      {"effects", "mass", -1, "effects[0].mass: "},
      {"effects", "affinity", 0, "effects[0].affinity: "},
      {"effects", "affinity", -2, "effects[0].affinity: "},
      {"effects", "sub_steps", 0, "effects[0].sub_steps: "},
      {"effects", "bumpy_epsilon", 5, "effects[0].bumpy_epsilon: "},
      {"effects", "gravity", json::array({0, 0, 0}), "effects[0].gravity: "},
      {"effects", "surface", "nowhere", "droplet_flow: the scene has no bump_surface with id \"nowhere\""},
      {"effects", "speed", 1, "effects[0].speed: unknown key"},
      {"objects", "tilt_deg", 120, "objects[0].tilt_deg: must be in [0, 90]"},
      {"objects", "bump_height", -1, "objects[0].bump_height: "},
      {"objects", "resolution", 1, "objects[0].resolution: "},
      {"objects", "texture", "/nonexistent/stone.jpg", "objects[0].texture: read_image: cannot read /nonexistent/stone.jpg"},
  };
  for (const auto& c : cases) {
    json j = droplet_scene_json();
    j[c.where][0][c.key] = c.value;
    const std::string error = error_of(j);
    EXPECT_NE(error.find(c.message), std::string::npos) << c.key << ": " << error;
  }
}

TEST(DropletEffectsTest, ACorruptTextureIsAClearError) {
  const auto path = std::filesystem::temp_directory_path() / "aquapool-droplet-corrupt.jpg";
  std::ofstream(path) << "not a jpeg at all";
  json j = droplet_scene_json();
  j["objects"][0]["texture"] = path.string();
  const std::string error = error_of(j);
  EXPECT_NE(error.find("objects[0].texture: read_image: cannot read " + path.string()), std::string::npos) << error;
  std::filesystem::remove(path);
}

TEST(DropletEffectsTest, TrailsWithoutAFlowAndAFlowWithoutASurfaceAreErrors) {
  json j = droplet_scene_json();
  j["effects"] = json::parse(R"([{"type": "droplet_trails"}])");
  EXPECT_NE(error_of(j).find("droplet_trails needs a droplet_flow"), std::string::npos) << error_of(j);
  j["effects"] = json::parse(R"([{"type": "droplet_flow"}])");
  j["objects"] = json::parse(R"([{"type": "fan"}])");
  EXPECT_NE(error_of(j).find("the scene has no bump_surface"), std::string::npos) << error_of(j);
}

}  // namespace
}  // namespace aquapool::render
