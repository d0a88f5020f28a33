#include "render/effect_registry.hpp"

#include "render/effects/curvilinear_smoothing.hpp"
#include "render/effects/droplet_flow.hpp"
#include "render/effects/droplet_trails.hpp"
#include "render/effects/fan_rotation.hpp"
#include "render/effects/image_based_lighting.hpp"
#include "render/effects/snow_accumulation.hpp"
#include "render/effects/snowfall.hpp"
#include "render/effects/turntable.hpp"

namespace aquapool::render {

const EffectRegistry& builtin_effects() {
  static const EffectRegistry registry = [] {
    EffectRegistry r("effect");
    r.add(std::string(kFanRotationType), make_fan_rotation);
    r.add(std::string(kDropletFlowType), make_droplet_flow);
    r.add(std::string(kDropletTrailsType), make_droplet_trails);
    r.add(std::string(kSnowAccumulationType), make_snow_accumulation);
    r.add(std::string(kSnowfallType), make_snowfall);
    r.add(std::string(kImageBasedLightingType), make_image_based_lighting);
    r.add(std::string(kCurvilinearSmoothingType), make_curvilinear_smoothing);
    r.add(std::string(kTurntableType), make_turntable);
    return r;
  }();
  return registry;
}

}  // namespace aquapool::render
