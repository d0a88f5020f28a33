#include "render/effect_registry.hpp"

#include "render/effects/fan_rotation.hpp"

namespace aquapool::render {

const EffectRegistry& builtin_effects() {
  static const EffectRegistry registry = [] {
    EffectRegistry r("effect");
    r.add(std::string(kFanRotationType), make_fan_rotation);
    return r;
  }();
  return registry;
}

}  // namespace aquapool::render
