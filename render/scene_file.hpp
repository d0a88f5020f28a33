#pragma once
// Scene files (JSON, schema in docs/SCENES.md) to Scene. Every error is a SceneError
// whose message starts with the JSON path: "objects[1].blades: must be an integer in
// [2, 64], got 1".

#include <cstdint>
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "render/effect_registry.hpp"
#include "render/object_registry.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

inline constexpr std::uint32_t kMaxFans = 10000;

struct SceneOptions {
  // Replaces "count" of every fan_grid object (the coherence benchmark sweeps 1…200
  // fans over one scene file). Throws SceneError if the scene has no fan_grid.
  std::optional<std::uint32_t> grid_count;
};

// `registry` and `objects` decide which effect and object types are known; their
// parameters are checked when World constructs them.
Scene parse_scene(const nlohmann::json& json, const SceneOptions& options = {},
                  const EffectRegistry& registry = builtin_effects(),
                  const ObjectRegistry& objects = builtin_objects());

// Throws SceneError "<file>: ..." if the file cannot be read or is not JSON, and the
// errors of parse_scene prefixed with the file name.
Scene load_scene(const std::filesystem::path& path, const SceneOptions& options = {},
                 const EffectRegistry& registry = builtin_effects(),
                 const ObjectRegistry& objects = builtin_objects());

}  // namespace aquapool::render
