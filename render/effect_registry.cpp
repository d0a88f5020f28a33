#include "render/effect_registry.hpp"

#include "render/effects/droplet_flow.hpp"
#include "render/effects/droplet_trails.hpp"
#include "render/effects/fan_rotation.hpp"
#include "render/effects/snow_accumulation.hpp"
#include "render/effects/snowfall.hpp"

namespace aquapool::render {

const EffectRegistry& builtin_effects() {
  static const EffectRegistry registry = [] {
    EffectRegistry r("effect");
    r.add(std::string(kFanRotationType), make_fan_rotation);
    r.add(std::string(kDropletFlowType), make_droplet_flow);
    r.add(std::string(kDropletTrailsType), make_droplet_trails);
    r.add(std::string(kSnowAccumulationType), make_snow_accumulation);
    r.add(std::string(kSnowfallType), make_snowfall);
    return r;
  }();
  return registry;
}

}  // namespace aquapool::render
