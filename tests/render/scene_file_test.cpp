#include "render/scene_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "render/error.hpp"
#include "render/world.hpp"

namespace aquapool::render {
namespace {

using nlohmann::json;

const std::filesystem::path kScenes = std::filesystem::path(AQUAPOOL_SOURCE_DIR) / "scenes";

json minimal_scene() {
  return json::parse(R"({
    "name": "t",
    "objects": [{"type": "fan"}, {"type": "fan", "position": [1, 0, 0]}],
    "effects": [{"type": "fan_rotation"}]
  })");
}

std::string error_of(const json& scene, const SceneOptions& options = {}) {
  try {
    parse_scene(scene, options);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SceneFileTest, MinimalSceneGetsDocumentedDefaults) {
  const Scene s = parse_scene(minimal_scene());
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.units, "m");
  ASSERT_EQ(s.fans.size(), 2u);
  EXPECT_EQ(s.fans[0].id, "fan0");
  EXPECT_EQ(s.fans[1].id, "fan1");
  EXPECT_EQ(s.fans[0].blades, 4u);
  EXPECT_DOUBLE_EQ(s.fans[0].scale, 0.5);
  EXPECT_EQ(s.fans[0].data_element, 0u);
  EXPECT_EQ(s.fans[1].data_element, 1u);  // fan i reads data element i
  EXPECT_DOUBLE_EQ(s.fans[1].position[0], 1.0);
  ASSERT_EQ(s.effects.size(), 1u);
  EXPECT_EQ(s.effects[0].type, "fan_rotation");
  EXPECT_EQ(s.effects[0].path, "effects[0]");
}

TEST(SceneFileTest, EffectsAreOptional) {
  json j = minimal_scene();
  j.erase("effects");
  EXPECT_TRUE(parse_scene(j).effects.empty());
}

const struct {
  const char* name;
  const char* patch;  // JSON merge patch (RFC 7386) applied to minimal_scene()
  const char* message;
} kInvalid[] = {
    {"missing_name", R"({"name": null})", "name: is required (a string)"},
    {"name_not_string", R"({"name": 5})", "name: must be a string, got 5"},
    {"units", R"({"units": "ft"})", "units: only \"m\" (metres) is supported, got \"ft\""},
    {"background_range", R"({"background": [0, 0, 2]})", "background: must be an [r, g, b] array of numbers in [0, 1]"},
    {"unknown_top_key", R"({"colour": [0, 0, 0]})", "colour: unknown key (known here:"},
    {"objects_missing", R"({"objects": null})", "objects: is required"},
    {"objects_not_array", R"({"objects": {}})", "objects: must be an array"},
    {"blades_too_few", R"({"objects": [{"type": "fan"}, {"type": "fan", "blades": 1}]})",
     "objects[1].blades: must be an integer in [2, 64], got 1"},
    {"blades_fraction", R"({"objects": [{"type": "fan", "blades": 2.5}]})",
     "objects[0].blades: must be an integer in [2, 64], got 2.5"},
    {"blades_negative", R"({"objects": [{"type": "fan", "blades": -3}]})",
     "objects[0].blades: must be an integer in [2, 64], got -3"},
    {"scale_zero", R"({"objects": [{"type": "fan", "scale": 0}]})", "objects[0].scale: must be a number > 0, got 0"},
    {"position_short", R"({"objects": [{"type": "fan", "position": [1, 2]}]})",
     "objects[0].position: must be an array of 3 finite numbers, got [1,2]"},
    {"color_string", R"({"objects": [{"type": "fan", "color": "red"}]})",
     "objects[0].color: must be an [r, g, b] array"},
    {"misspelt_key", R"({"objects": [{"type": "fan", "bladez": 3}]})", "objects[0].bladez: unknown key"},
    {"object_type", R"({"objects": [{"type": "cube"}]})",
     "objects[0].type: unknown object type \"cube\" (known: fan, fan_grid, "},
    {"object_not_object", R"({"objects": [3]})", "objects[0]: must be an object, got 3"},
    {"duplicate_id", R"({"objects": [{"type": "fan", "id": "a"}, {"type": "fan", "id": "a"}]})",
     "objects[1].id: \"a\" is already used by objects[0]"},
    {"grid_no_spacing", R"({"objects": [{"type": "fan_grid", "count": 4, "columns": 2}]})",
     "objects[0].spacing: is required (a number)"},
    {"grid_count_zero", R"({"objects": [{"type": "fan_grid", "count": 0, "columns": 2, "spacing": 1}]})",
     "objects[0].count: must be an integer in [1, 10000], got 0"},
    {"grid_too_many", R"({"objects": [{"type": "fan_grid", "count": 10000, "columns": 100, "spacing": 1}, {"type": "fan"}]})",
     "objects[1]: the scene would have more than 10000 fans"},
    {"effect_type", R"({"effects": [{"type": "snowstorm"}]})",
     "effects[0].type: unknown effect type \"snowstorm\" (known: "},
    {"effect_twice", R"({"effects": [{"type": "fan_rotation"}, {"type": "fan_rotation"}]})",
     "effects[1].type: fan_rotation is already declared at effects[0]"},
    {"effects_not_array", R"({"effects": {"type": "fan_rotation"}})", "effects: must be an array"},
    {"view_far", R"({"view": {"near": 1, "far": 0.5}})", "view.far: must be greater than near"},
    {"view_overhead", R"({"view": {"eye": [0, 5, 0]}})", "view.eye: must not be straight above or below"},
    {"view_key", R"({"view": {"fov": 60}})", "view.fov: unknown key"},
};

TEST(SceneFileTest, InvalidScenesNameTheJsonPathAndTheProblem) {
  for (const auto& d : kInvalid) {
    SCOPED_TRACE(d.name);
    json j = minimal_scene();
    j.merge_patch(json::parse(d.patch));
    const std::string message = error_of(j);
    EXPECT_NE(message.find(d.message), std::string::npos) << message;
  }
}

TEST(SceneFileTest, SceneMustBeAnObject) {
  EXPECT_EQ(error_of(json::array()), "scene: must be an object, got []");
}

TEST(SceneFileTest, PaperFanSceneLoads) {
  const Scene s = load_scene(kScenes / "fan.json");
  EXPECT_EQ(s.name, "fan");
  ASSERT_EQ(s.fans.size(), 1u);
  EXPECT_EQ(s.fans[0].blades, 4u);
  ASSERT_EQ(s.effects.size(), 1u);
  EXPECT_EQ(s.effects[0].type, "fan_rotation");
}

TEST(SceneFileTest, GridCountOverrideKeepsEveryFanInPlace) {
  const Scene full = load_scene(kScenes / "fans-200.json");
  ASSERT_EQ(full.fans.size(), 200u);
  for (const std::uint32_t n : {1u, 20u, 50u, 100u, 150u, 180u, 200u}) {
    SCOPED_TRACE(n);
    const Scene s = load_scene(kScenes / "fans-200.json", {.grid_count = n});
    ASSERT_EQ(s.fans.size(), n);
    for (std::uint32_t i = 0; i < n; ++i) {
      EXPECT_EQ(s.fans[i].position, full.fans[i].position);
      EXPECT_EQ(s.fans[i].data_element, i);
    }
  }
  EXPECT_EQ(full.fans[17].id, "fans[17]");
}

TEST(SceneFileTest, GridLaysOutRowsFromTheTopLeft) {
  json j = minimal_scene();
  j["objects"] = json::parse(R"([{"type": "fan_grid", "count": 5, "columns": 2, "spacing": 0.5, "origin": [1, 2, 3]}])");
  const Scene s = parse_scene(j);
  ASSERT_EQ(s.fans.size(), 5u);
  EXPECT_EQ(s.fans[1].position, (std::array<double, 3>{1.5, 2, 3}));
  EXPECT_EQ(s.fans[2].position, (std::array<double, 3>{1, 1.5, 3}));
  EXPECT_EQ(s.fans[4].position, (std::array<double, 3>{1, 1, 3}));
}

TEST(SceneFileTest, GridCountOverrideNeedsAGridAndAValidCount) {
  EXPECT_NE(error_of(minimal_scene(), {.grid_count = 5}).find("SceneOptions.grid_count: scene \"t\" has no fan_grid"),
            std::string::npos);
  json j = minimal_scene();
  j["objects"] = json::parse(R"([{"type": "fan_grid", "count": 5, "columns": 2, "spacing": 0.5}])");
  EXPECT_NE(error_of(j, {.grid_count = 0}).find("SceneOptions.grid_count: must be in [1, 10000], got 0"),
            std::string::npos);
}

class SceneFileOnDiskTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    const auto path = std::filesystem::path(::testing::TempDir()) /
                      ("scene_" + std::to_string(::getpid()) + ".json");
    std::ofstream(path) << text;
    written_ = path;
    return path;
  }
  void TearDown() override {
    if (!written_.empty()) std::filesystem::remove(written_);
  }
  std::filesystem::path written_;
};

TEST_F(SceneFileOnDiskTest, FileErrorsNameTheFile) {
  const auto bad_json = write("{\"name\": ");
  try {
    load_scene(bad_json);
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(bad_json.string() + ": not valid JSON", 0), 0u) << e.what();
  }
  const auto bad_field = write(R"({"name": "x", "objects": [{"type": "fan", "blades": 1}]})");
  try {
    load_scene(bad_field);
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), bad_field.string() + ": objects[0].blades: must be an integer in [2, 64], got 1");
  }
  EXPECT_THROW(load_scene("/nonexistent/scene.json"), SceneError);
}

TEST(SceneFileTest, EffectParametersAreCheckedWhenTheWorldBuildsThem) {
  json j = minimal_scene();
  j["effects"] = json::parse(R"([{"type": "fan_rotation", "pool": 3}])");
  try {
    World world(parse_scene(j));
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "effects[0].pool: must be a string, got 3");
  }
  j["effects"] = json::parse(R"([{"type": "fan_rotation", "speed": 3}])");
  try {
    World world(parse_scene(j));
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("effects[0].speed: unknown key (known here: pool, type)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aquapool::render
