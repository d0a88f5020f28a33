#pragma once
// image_based_lighting: lights every mesh object of the scene from an HDR panorama's
// irradiance map (render/ibl/), per vertex (the paper) or per pixel (a GLSL lookup),
// with exposure and tone map, and draws the panorama as the background. The map is
// computed when the scene is built (or read from the disk cache); a scene that does
// not declare this effect loads no panorama. Keys: docs/SCENES.md, docs/LIGHTING.md.

#include <memory>
#include <string_view>

#include "render/effect.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

inline constexpr std::string_view kImageBasedLightingType = "image_based_lighting";

std::unique_ptr<Effect> make_image_based_lighting(const EffectSpec& spec, const Scene& scene);

}  // namespace aquapool::render
