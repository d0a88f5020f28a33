#pragma once
// fan_rotation: each fan's angle is float 0 (degrees) of its data element in a data
// pool (param "pool", default "fan"). Until the pool holds a finite value for a fan,
// the fan keeps its last angle (0 at start): a node that joins late or misses an
// update draws the state it has rather than failing.

#include <memory>
#include <string_view>

#include "render/effect.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

inline constexpr std::string_view kFanRotationType = "fan_rotation";

std::unique_ptr<Effect> make_fan_rotation(const EffectSpec& spec, const Scene& scene);

}  // namespace aquapool::render
