#include "render/effect_registry.hpp"

#include "render/effects/droplet_flow.hpp"
#include "render/effects/droplet_trails.hpp"
#include "render/effects/fan_rotation.hpp"

namespace aquapool::render {

const EffectRegistry& builtin_effects() {
  static const EffectRegistry registry = [] {
    EffectRegistry r("effect");
    r.add(std::string(kFanRotationType), make_fan_rotation);
    r.add(std::string(kDropletFlowType), make_droplet_flow);
    r.add(std::string(kDropletTrailsType), make_droplet_trails);
    return r;
  }();
  return registry;
}

}  // namespace aquapool::render
