// The lit-object scene's parts without GL: only what the scene declares is computed
// (no panorama without image_based_lighting, the mesh as loaded without
// curvilinear_smoothing), the turntable follows the tick, and bad parameters are
// errors naming the JSON path.

#include <gtest/gtest.h>

#include <filesystem>

#include "render/error.hpp"
#include "render/ibl/panorama.hpp"
#include "render/objects/mesh_object.hpp"
#include "render/scene_file.hpp"
#include "render/world.hpp"

namespace aquapool::render {
namespace {

using nlohmann::json;

const std::string kPanorama = "/usr/share/blender/datafiles/studiolights/world/forest.exr";

std::filesystem::path cache_dir() {
  return std::filesystem::temp_directory_path() / ("aqp-lit-scene-cache-" + std::to_string(::getpid()));
}

// A World whose mesh objects the test can inspect.
struct Built {
  std::vector<MeshObject*> meshes;
  std::unique_ptr<World> world;
};

Built build(const json& effects, const json& mesh = {{"type", "mesh"}, {"torus", json::object()}}) {
  Built built;
  ObjectRegistry objects("object");
  objects.add("mesh", [&built](const ObjectSpec& spec, const Scene& scene) {
    auto object = make_mesh_object(spec, scene);
    built.meshes.push_back(static_cast<MeshObject*>(object.get()));
    return object;
  });
  const json j = {{"name", "lit"}, {"objects", json::array({mesh})}, {"effects", effects}};
  built.world = std::make_unique<World>(parse_scene(j, {}, builtin_effects(), objects), builtin_effects(), objects);
  return built;
}

json ibl(const json& extra = json::object()) {
  json e = {{"type", "image_based_lighting"}, {"panorama", kPanorama}, {"map_width", 16},
            {"background", "none"}, {"cache_dir", cache_dir().string()}};
  e.update(extra);
  return e;
}

std::string error_of(const json& effects, const json& mesh = {{"type", "mesh"}, {"torus", json::object()}}) {
  try {
    build(effects, mesh);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LitSceneTest, WithoutImageBasedLightingNoPanoramaIsLoaded) {
  const std::uint64_t before = ibl::panorama_load_count();
  Built plain = build(json::array({{{"type", "turntable"}}, {{"type", "curvilinear_smoothing"}}}));
  EXPECT_EQ(ibl::panorama_load_count(), before);
  std::filesystem::remove_all(cache_dir());
  Built lit = build(json::array({ibl()}));
  EXPECT_EQ(ibl::panorama_load_count(), before + 1);  // the cache was empty: one decode
  std::filesystem::remove_all(cache_dir());
}

TEST(LitSceneTest, WithoutCurvilinearSmoothingTheMeshIsDrawnAsLoaded) {
  Built plain = build(json::array({ibl()}));
  ASSERT_EQ(plain.meshes.size(), 1u);
  EXPECT_EQ(&plain.meshes[0]->drawn(), &plain.meshes[0]->loaded());
  Built smooth = build(json::array({{{"type", "curvilinear_smoothing"}, {"level", 2}}}));
  EXPECT_EQ(smooth.meshes[0]->drawn().triangle_count(), 16 * smooth.meshes[0]->loaded().triangle_count());
  std::filesystem::remove_all(cache_dir());
}

TEST(LitSceneTest, TurntableAngleIsAFunctionOfTheTickAlone) {
  Built built = build(json::array({{{"type", "turntable"}, {"pool", "turn"}, {"degrees_per_tick", 3}}}),
                      {{"type", "mesh"}, {"torus", json::object()}, {"turn_deg", 10}});
  EXPECT_EQ(built.world->data_pools(), std::vector<std::string>{"turn"});
  built.world->step({.tick = 5, .data = {}});
  EXPECT_DOUBLE_EQ(built.meshes[0]->placement().turn_deg, 25.0);
  built.world->step({.tick = 1000, .data = {}});  // skipped ticks: the same as a node that saw each one
  EXPECT_DOUBLE_EQ(built.meshes[0]->placement().turn_deg, 10.0 + std::fmod(3000.0, 360.0));
}

TEST(LitSceneTest, BadParametersNameTheirPath) {
  const struct {
    json effects;
    json mesh;
    const char* expected;
  } cases[] = {
      {json::array({ibl({{"method", "exact"}})}), {{"type", "mesh"}, {"torus", json::object()}},
       "effects[0].method: unknown irradiance method"},
      {json::array({ibl({{"mode", "per_face"}})}), {{"type", "mesh"}, {"torus", json::object()}}, "effects[0].mode"},
      {json::array({ibl({{"max_error", 0.01}, {"method", "sh9"}})}), {{"type", "mesh"}, {"torus", json::object()}},
       "effects[0].max_error: give either max_error or method, not both"},
      {json::array({ibl({{"max_error", -0.01}})}), {{"type", "mesh"}, {"torus", json::object()}},
       "effects[0].max_error: max_error must be a number in (0, 1]"},
      {json::array({ibl({{"max_error", 0}})}), {{"type", "mesh"}, {"torus", json::object()}},
       "effects[0].max_error: max_error must be a number in (0, 1]"},
      {json::array({ibl({{"max_error", "1%"}})}), {{"type", "mesh"}, {"torus", json::object()}},
       "effects[0].max_error: must be a number"},
      {json::array({ibl({{"max_error", 1e-9}})}), {{"type", "mesh"}, {"torus", json::object()}},
       "effects[0].max_error: max_error 1e-07 % is met by no method"},
      {json::array({ibl({{"map_width", 15}})}), {{"type", "mesh"}, {"torus", json::object()}}, "effects[0].map_width: must be even"},
      {json::array({ibl({{"panorama", "/nonexistent.exr"}})}), {{"type", "mesh"}, {"torus", json::object()}},
       "effects[0].panorama: /nonexistent.exr: cannot open"},
      {json::array({{{"type", "curvilinear_smoothing"}, {"level", 9}}}), {{"type", "mesh"}, {"torus", json::object()}},
       "effects[0].level"},
      {json::array(), {{"type", "mesh"}}, "objects[0].file: give exactly one"},
      {json::array(), {{"type", "mesh"}, {"file", "/usr/share/assimp/models/invalid/empty.obj"}},
       "objects[0].file: /usr/share/assimp/models/invalid/empty.obj"},
      {json::array(), {{"type", "mesh"}, {"torus", {{"major_radius", 0.2}, {"minor_radius", 0.5}}}},
       "objects[0].torus: torus: need 0 < minor_radius < major_radius"},
      {json::array(), {{"type", "mesh"}, {"torus", json::object()}, {"colour", {1, 1, 1}}}, "objects[0].colour: unknown key"},
  };
  for (const auto& c : cases) {
    const std::string message = error_of(c.effects, c.mesh);
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
}

TEST(LitSceneTest, EffectsWithoutAMeshAreSceneErrors) {
  const json fan_only = {{"name", "t"}, {"objects", json::array({{{"type", "fan"}}})},
                         {"effects", json::array({{{"type", "turntable"}}})}};
  EXPECT_THROW(World(parse_scene(fan_only)), SceneError);
}

}  // namespace
}  // namespace aquapool::render
