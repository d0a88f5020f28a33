#include "render/effect_registry.hpp"

#include <stdexcept>

#include "render/effects/fan_rotation.hpp"
#include "render/error.hpp"

namespace aquapool::render {

void EffectRegistry::add(std::string type, EffectFactory factory) {
  if (factories_.contains(type)) {
    throw std::invalid_argument("EffectRegistry::add: effect type " + type + " is already registered");
  }
  factories_.emplace(std::move(type), std::move(factory));
}

bool EffectRegistry::contains(std::string_view type) const { return factories_.contains(type); }

std::vector<std::string> EffectRegistry::types() const {
  std::vector<std::string> names;
  for (const auto& [name, factory] : factories_) names.push_back(name);
  return names;
}

std::unique_ptr<Effect> EffectRegistry::create(const EffectSpec& spec, const Scene& scene) const {
  const auto it = factories_.find(spec.type);
  if (it == factories_.end()) {
    std::string known;
    for (const auto& name : types()) known += (known.empty() ? "" : ", ") + name;
    throw SceneError(spec.path + ".type: unknown effect type \"" + spec.type + "\" (known: " + known + ")");
  }
  return it->second(spec, scene);
}

const EffectRegistry& builtin_effects() {
  static const EffectRegistry registry = [] {
    EffectRegistry r;
    r.add(std::string(kFanRotationType), make_fan_rotation);
    return r;
  }();
  return registry;
}

}  // namespace aquapool::render
