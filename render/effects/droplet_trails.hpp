#pragma once
// droplet_trails: wet trails behind the droplets of droplet_flow (droplet paper,
// §3.3.1): the texels a droplet covered get darker and glossier on the bump_surface,
// drying in dry_ticks. Only a scene that declares it gets a wet map.

#include <memory>
#include <string_view>

#include "render/effect.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

inline constexpr std::string_view kDropletTrailsType = "droplet_trails";

std::unique_ptr<Effect> make_droplet_trails(const EffectSpec& spec, const Scene& scene);

}  // namespace aquapool::render
