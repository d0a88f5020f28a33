#pragma once
// The effect types aquapool ships.

#include "render/effect.hpp"
#include "render/type_registry.hpp"

namespace aquapool::render {

using EffectRegistry = TypeRegistry<Effect>;
using EffectFactory = EffectRegistry::Factory;

// fan_rotation, and the effects of the simulation scenes.
const EffectRegistry& builtin_effects();

}  // namespace aquapool::render
