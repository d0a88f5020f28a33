#pragma once
// turntable: turns every mesh object about its vertical axis by `degrees_per_tick`
// times the simulation tick, which a render node takes from the version of the data
// pool `pool` (aquapool-animator --pool turn commits to it at a fixed rate). The angle
// is a function of the tick alone, so a node that starts late or skips ticks shows
// what every other node shows.

#include <memory>
#include <string_view>

#include "render/effect.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

inline constexpr std::string_view kTurntableType = "turntable";

std::unique_ptr<Effect> make_turntable(const EffectSpec& spec, const Scene& scene);

}  // namespace aquapool::render
