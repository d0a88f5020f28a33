#pragma once
// Effect types by name. A scene constructs only the effects it declares (World does it
// through create()); a registered type that no scene names is never built or stepped.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "render/effect.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

// Builds an effect from its scene entry; throws SceneError prefixed with spec.path for
// a bad parameter.
using EffectFactory = std::function<std::unique_ptr<Effect>(const EffectSpec& spec, const Scene& scene)>;

class EffectRegistry {
 public:
  // Throws std::invalid_argument if `type` is already registered.
  void add(std::string type, EffectFactory factory);
  bool contains(std::string_view type) const;
  // Sorted, for error messages ("known: fan_rotation, snowfall").
  std::vector<std::string> types() const;
  // Throws SceneError naming the known types if spec.type is not registered.
  std::unique_ptr<Effect> create(const EffectSpec& spec, const Scene& scene) const;

 private:
  std::map<std::string, EffectFactory, std::less<>> factories_;
};

// The effects aquapool ships: fan_rotation.
const EffectRegistry& builtin_effects();

}  // namespace aquapool::render
