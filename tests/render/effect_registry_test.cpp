#include "render/effect_registry.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "render/effects/fan_rotation.hpp"
#include "render/error.hpp"
#include "render/scene_file.hpp"
#include "render/world.hpp"

namespace aquapool::render {
namespace {

using nlohmann::json;

struct Counters {
  int constructed = 0;
  int stepped = 0;
  int applied = 0;
};

// An effect that only counts what is done to it.
class CountingEffect final : public Effect {
 public:
  explicit CountingEffect(Counters& counters) : counters_(counters) { ++counters_.constructed; }
  void step(const SimulationInput&) override { ++counters_.stepped; }
  void apply(FrameState&) const override { ++counters_.applied; }

 private:
  Counters& counters_;
};

EffectRegistry registry_with_counter(Counters& counters) {
  EffectRegistry registry;
  registry.add("fan_rotation", make_fan_rotation);
  registry.add("counting", [&counters](const EffectSpec&, const Scene&) {
    return std::make_unique<CountingEffect>(counters);
  });
  return registry;
}

Scene scene_declaring(const json& effects, const EffectRegistry& registry) {
  json j = {{"name", "t"}, {"objects", json::array({{{"type", "fan"}}})}, {"effects", effects}};
  return parse_scene(j, {}, registry);
}

TEST(EffectRegistryTest, undeclared_effect_is_never_constructed_nor_stepped) {
  Counters counters;
  const EffectRegistry registry = registry_with_counter(counters);
  World world(scene_declaring(json::parse(R"([{"type": "fan_rotation"}])"), registry), registry);
  for (int frame = 0; frame < 10; ++frame) world.step({.tick = static_cast<std::uint64_t>(frame), .data = {}});
  EXPECT_EQ(world.effect_count(), 1u);
  EXPECT_EQ(counters.constructed, 0);
  EXPECT_EQ(counters.stepped, 0);
  EXPECT_EQ(counters.applied, 0);
}

TEST(EffectRegistryTest, declared_effect_is_constructed_once_and_stepped_every_frame) {
  Counters counters;
  const EffectRegistry registry = registry_with_counter(counters);
  World world(scene_declaring(json::parse(R"([{"type": "counting"}])"), registry), registry);
  EXPECT_EQ(counters.constructed, 1);
  EXPECT_EQ(counters.stepped, 0);
  for (int frame = 0; frame < 10; ++frame) world.step({.tick = static_cast<std::uint64_t>(frame), .data = {}});
  EXPECT_EQ(world.effect_count(), 1u);
  EXPECT_EQ(counters.constructed, 1);
  EXPECT_EQ(counters.stepped, 10);
  EXPECT_EQ(counters.applied, 10);
}

TEST(EffectRegistryTest, scene_without_effects_builds_none) {
  Counters counters;
  const EffectRegistry registry = registry_with_counter(counters);
  World world(scene_declaring(json::array(), registry), registry);
  world.step({});
  EXPECT_EQ(world.effect_count(), 0u);
  EXPECT_EQ(counters.constructed, 0);
  EXPECT_EQ(world.state().fan_angle_deg, std::vector<double>{0.0});
}

TEST(EffectRegistryTest, builtin_registry_knows_fan_rotation) {
  EXPECT_EQ(builtin_effects().types(), std::vector<std::string>{"fan_rotation"});
  EXPECT_TRUE(builtin_effects().contains("fan_rotation"));
  EXPECT_FALSE(builtin_effects().contains("counting"));
}

TEST(EffectRegistryTest, type_registered_twice_is_refused) {
  Counters counters;
  EffectRegistry registry = registry_with_counter(counters);
  try {
    registry.add("counting", [](const EffectSpec&, const Scene&) { return std::unique_ptr<Effect>(); });
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "EffectRegistry::add: effect type counting is already registered");
  }
}

TEST(EffectRegistryTest, unknown_type_names_the_known_ones) {
  Counters counters;
  const EffectRegistry registry = registry_with_counter(counters);
  const EffectSpec spec{.type = "snowfall", .params = json::object(), .path = "effects[2]"};
  try {
    registry.create(spec, Scene{});
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "effects[2].type: unknown effect type \"snowfall\" (known: counting, fan_rotation)");
  }
}

}  // namespace
}  // namespace aquapool::render
