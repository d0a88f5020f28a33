#pragma once
// A loaded scene: what to draw and which effects animate it. Built by scene_file.hpp;
// the schema is in docs/SCENES.md. Grids are expanded: `fans` lists every fan.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/view.hpp"

namespace aquapool::render {

using Color = std::array<float, 3>;

// A fan in the scene's x-y plane, facing +z; angle 0 points blade 0 along +x and
// positive angles turn it counter-clockwise as seen from +z.
struct Fan {
  std::string id;
  std::array<double, 3> position{0, 0, 0};
  double scale = 0.5;  // radius of the blade tips, in scene units
  std::uint32_t blades = 4;
  Color color{0.95f, 0.95f, 0.9f};         // blades
  Color accent_color{1.0f, 0.55f, 0.1f};   // blade 0, so that a turn of 360°/blades is visible
  Color hub_color{0.2f, 0.65f, 1.0f};
  std::uint32_t data_element = 0;  // element of the effect's data pool holding this fan's angle
};

// One entry of "effects", or one object of "objects" that is not a fan: its type and
// the whole JSON object, for the type's factory (render/type_registry.hpp).
struct TypedSpec {
  std::string type;
  nlohmann::json params;
  std::string path;  // "effects[0]", to prefix the factory's errors
};
using EffectSpec = TypedSpec;
using ObjectSpec = TypedSpec;

struct Scene {
  std::string name;
  std::string units = "m";
  Color background{0.03f, 0.03f, 0.06f};
  View view;
  std::vector<Fan> fans;
  std::vector<ObjectSpec> objects;  // built by World, drawn after the fans
  std::vector<EffectSpec> effects;
};

}  // namespace aquapool::render
