#include "render/effects/fan_rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "render/error.hpp"
#include "render/scene_file.hpp"
#include "render/world.hpp"

namespace aquapool::render {
namespace {

using nlohmann::json;

World three_fans(const char* effect = R"({"type": "fan_rotation"})") {
  json j = {{"name", "t"},
            {"objects", json::parse(R"([{"type": "fan"}, {"type": "fan", "data_element": 5}, {"type": "fan"}])")},
            {"effects", json::array({json::parse(effect)})}};
  return World(parse_scene(j));
}

SimulationInput angles(const char* pool, DataElements elements) {
  SimulationInput input;
  input.data[pool] = std::move(elements);
  return input;
}

TEST(FanRotationTest, EachFanReadsFloat0OfItsDataElement) {
  World world = three_fans();
  world.step(angles("fan", {{10, 99}, {20}, {30}, {40}, {50}, {60}}));
  EXPECT_EQ(world.state().fan_angle_deg, (std::vector<double>{10, 60, 30}));
}

TEST(FanRotationTest, ReadsThePoolTheSceneNames) {
  World world = three_fans(R"({"type": "fan_rotation", "pool": "rotors"})");
  world.step(angles("fan", {{1}, {2}, {3}, {4}, {5}, {6}}));
  EXPECT_EQ(world.state().fan_angle_deg, (std::vector<double>{0, 0, 0}));
  world.step(angles("rotors", {{1}, {2}, {3}, {4}, {5}, {6}}));
  EXPECT_EQ(world.state().fan_angle_deg, (std::vector<double>{1, 6, 3}));
}

TEST(FanRotationTest, MissingOrNonFiniteValuesKeepTheLastAngle) {
  World world = three_fans();
  world.step(angles("fan", {{10}, {20}, {30}, {40}, {50}, {60}}));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  world.step(angles("fan", {{nan}, {21}, {}}));  // fan 0 NaN, fan 1 (element 5) missing, fan 2 empty
  EXPECT_EQ(world.state().fan_angle_deg, (std::vector<double>{10, 60, 30}));
  world.step({});
  EXPECT_EQ(world.state().fan_angle_deg, (std::vector<double>{10, 60, 30}));
}

TEST(FanRotationTest, EmptyPoolNameIsRefused) {
  EXPECT_THROW(three_fans(R"({"type": "fan_rotation", "pool": ""})"), SceneError);
}

}  // namespace
}  // namespace aquapool::render
