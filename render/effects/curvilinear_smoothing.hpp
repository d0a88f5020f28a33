#pragma once
// curvilinear_smoothing: replaces each mesh object's geometry by its quadratic
// curvilinear triangles refined to `level` (render/mesh/curvilinear.hpp), once, when
// the scene is built. Without this effect a mesh is drawn exactly as loaded.

#include <memory>
#include <string_view>

#include "render/effect.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

inline constexpr std::string_view kCurvilinearSmoothingType = "curvilinear_smoothing";

std::unique_ptr<Effect> make_curvilinear_smoothing(const EffectSpec& spec, const Scene& scene);

}  // namespace aquapool::render
