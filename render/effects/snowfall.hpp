#pragma once
// snowfall: the falling flakes (§3 of the snow paper), a seeded particle system drawn
// as camera-facing billboards, landing in the scene's snow_accumulation effect. The
// simulation tick is the version of data pool `pool`, and a tick lasts
// `seconds_per_tick` simulated seconds: a node that starts late, or skips ticks, steps
// every tick from the last one it simulated (from 0 after a tick that went back), so
// it holds the same flakes and snow as a node that saw every tick. Ticks past
// `max_tick` are not simulated: the snow stops there, and no pool value can make a
// node loop without bound. Parameters: docs/SNOW.md.

#include <memory>
#include <string_view>

#include "render/effect.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

inline constexpr std::string_view kSnowfallType = "snowfall";

std::unique_ptr<Effect> make_snowfall(const EffectSpec& spec, const Scene& scene);

}  // namespace aquapool::render
