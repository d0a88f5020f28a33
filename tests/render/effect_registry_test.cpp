#include "render/effect_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "render/effects/fan_rotation.hpp"
#include "render/object_registry.hpp"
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
  EffectRegistry registry("effect");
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

TEST(EffectRegistryTest, UndeclaredEffectIsNeverConstructedNorStepped) {
  Counters counters;
  const EffectRegistry registry = registry_with_counter(counters);
  World world(scene_declaring(json::parse(R"([{"type": "fan_rotation"}])"), registry), registry);
  for (int frame = 0; frame < 10; ++frame) world.step({.tick = static_cast<std::uint64_t>(frame), .data = {}});
  EXPECT_EQ(world.effect_count(), 1u);
  EXPECT_EQ(counters.constructed, 0);
  EXPECT_EQ(counters.stepped, 0);
  EXPECT_EQ(counters.applied, 0);
}

TEST(EffectRegistryTest, DeclaredEffectIsConstructedOnceAndSteppedEveryFrame) {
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

TEST(EffectRegistryTest, SceneWithoutEffectsBuildsNone) {
  Counters counters;
  const EffectRegistry registry = registry_with_counter(counters);
  World world(scene_declaring(json::array(), registry), registry);
  world.step({});
  EXPECT_EQ(world.effect_count(), 0u);
  EXPECT_EQ(counters.constructed, 0);
  EXPECT_EQ(world.state().fan_angle_deg, std::vector<double>{0.0});
}

TEST(EffectRegistryTest, BuiltinRegistryKnowsFanRotation) {
  // Other scenes register their own effects too; the list stays sorted for messages.
  const std::vector<std::string> types = builtin_effects().types();
  EXPECT_TRUE(std::is_sorted(types.begin(), types.end()));
  EXPECT_NE(std::find(types.begin(), types.end(), "fan_rotation"), types.end());
  EXPECT_TRUE(builtin_effects().contains("fan_rotation"));
  EXPECT_FALSE(builtin_effects().contains("counting"));
}

TEST(EffectRegistryTest, TypeRegisteredTwiceIsRefused) {
  Counters counters;
  EffectRegistry registry = registry_with_counter(counters);
  try {
    registry.add("counting", [](const EffectSpec&, const Scene&) { return std::unique_ptr<Effect>(); });
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "TypeRegistry::add: effect type counting is already registered");
  }
}

TEST(EffectRegistryTest, UnknownTypeNamesTheKnownOnes) {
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

// An object that only counts its draws, and an effect that finds it through connect().
class CountingObject final : public SceneObject {
 public:
  CountingObject(std::string id, Counters& counters) : SceneObject(std::move(id)), counters_(counters) {
    ++counters_.constructed;
  }
  void draw(const DrawContext&) const override { ++counters_.applied; }

 private:
  Counters& counters_;
};

class ObjectFinder final : public Effect {
 public:
  void step(const SimulationInput&) override {}
  void apply(FrameState&) const override {}
  void connect(const WorldParts& parts) override {
    const auto found = parts.objects_of_type<CountingObject>();
    if (found.empty()) throw SceneError("object_finder: the scene has no counting object");
    found_ids.clear();
    for (const CountingObject* object : found) found_ids.push_back(object->id());
  }
  std::vector<std::string> found_ids;
};

struct ObjectFixture {
  Counters counters;
  EffectRegistry effects{"effect"};
  ObjectRegistry objects{"object"};
  ObjectFinder* finder = nullptr;

  ObjectFixture() {
    effects.add("object_finder", [this](const EffectSpec&, const Scene&) {
      auto effect = std::make_unique<ObjectFinder>();
      finder = effect.get();
      return effect;
    });
    objects.add("counting", [this](const ObjectSpec& spec, const Scene&) {
      return std::make_unique<CountingObject>(spec.params.at("id").get<std::string>(), counters);
    });
  }

  Scene scene(const json& objects_json, const json& effects_json) const {
    return parse_scene({{"name", "t"}, {"objects", objects_json}, {"effects", effects_json}}, {}, effects, objects);
  }
};

TEST(ObjectRegistryTest, DeclaredObjectsAreBuiltInOrderAndFoundByEffects) {
  ObjectFixture f;
  const World world(f.scene(json::parse(R"([{"type": "counting", "id": "street"}, {"type": "counting"}])"),
                            json::parse(R"([{"type": "object_finder"}])")),
                    f.effects, f.objects);
  EXPECT_EQ(world.object_count(), 2u);
  EXPECT_EQ(f.counters.constructed, 2);
  ASSERT_NE(f.finder, nullptr);
  EXPECT_EQ(f.finder->found_ids, (std::vector<std::string>{"street", "counting1"}));
}

TEST(ObjectRegistryTest, UndeclaredObjectIsNeverBuilt) {
  ObjectFixture f;
  const World world(f.scene(json::parse(R"([{"type": "fan"}])"), json::array()), f.effects, f.objects);
  EXPECT_EQ(world.object_count(), 0u);
  EXPECT_EQ(f.counters.constructed, 0);
}

TEST(ObjectRegistryTest, EffectMissingItsObjectFailsAtConnect) {
  ObjectFixture f;
  try {
    const World world(f.scene(json::parse(R"([{"type": "fan"}])"), json::parse(R"([{"type": "object_finder"}])")),
                      f.effects, f.objects);
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "object_finder: the scene has no counting object");
  }
}

TEST(ObjectRegistryTest, ObjectIdsAreUniqueAcrossFansAndObjects) {
  ObjectFixture f;
  try {
    f.scene(json::parse(R"([{"type": "fan", "id": "a"}, {"type": "counting", "id": "a"}])"), json::array());
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "objects[1].id: \"a\" is already used by objects[0]");
  }
}

}  // namespace
}  // namespace aquapool::render
