#pragma once
// snow_accumulation: the snow lying on the covers of every street of the scene (§3 of
// the snow paper): one height matrix per cover, triangulated in `pattern`, shaded by
// Gouraud with vertex normals by `normals`, blended from transparent to white as it
// deepens, with side walls, soft edges, thicker snow by the walls and the kerb rule.
// It starts at `preset_depth` everywhere and changes only when a snowfall effect
// deposits flakes into it; without one it is a still cover and builds no particle
// system. Parameters: docs/SNOW.md.

#include <memory>
#include <string_view>

#include "render/effect.hpp"
#include "render/scene.hpp"
#include "render/snow/snow_field.hpp"

namespace aquapool::render {

inline constexpr std::string_view kSnowAccumulationType = "snow_accumulation";

class SnowAccumulation : public Effect {
 public:
  // The snow of every cover, for snowfall to land flakes in. Valid after connect().
  virtual snow::SnowField& field() = 0;
  // A fresh field at the preset depth (kerb joins undone too), for a snowfall that
  // must replay from tick 0. Invalidates references from field().
  virtual void reset() = 0;
};

std::unique_ptr<Effect> make_snow_accumulation(const EffectSpec& spec, const Scene& scene);

}  // namespace aquapool::render
