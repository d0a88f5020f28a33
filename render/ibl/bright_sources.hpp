#pragma once
// Takes the brightest parts of a panorama out as lights, so that SH9 only has to
// represent the rest. A small bright source (the sun, a lamp, the moon) has most of its
// irradiance above SH band 2; projected onto nine coefficients it rings, and on the far
// side, where the true irradiance is small, the ringing is many times the signal.
//
// The split is exact: every texel brighter (in luminance) than a threshold t keeps t in
// the residual and gives the excess, with its colour, to a light; L = residual + lights
// texel by texel. The excess is gathered per block of kSourceBlock × kSourceBlock texels
// into one light: its power, its power-weighted direction and its spread. A light is lit
// as a uniform cap (cap_irradiance.hpp) as spread out as its excess: the cap whose mean
// cosine to its axis is the excess's mean resultant length R̄ = |Σ w ω| / Σ w, of solid
// angle 4π(1 − R̄). A sun in a block of sky is then a small cap at the sun, not the
// block spread evenly, and a single texel is a point, as brute force counts it.
//
// The threshold is the larger of kSourceFloor × the mean luminance and the brightness
// that leaves at most `max_lights` blocks above it (which bounds the cost of lighting
// them). The floor is low on purpose: the residual SH9 must represent is then nearly
// flat, and on Blender's studio lights a quarter of the mean with 1024 lights measured
// within 0.4 % mean and 4.9 % worst of brute force (docs/LIGHTING.md). A black panorama
// gives no lights; max_lights = 0 gives none and leaves plain SH9.
//
// Pure functions of their inputs; the panorama must be sanitized (finite, ≥ 0), as
// load_panorama leaves it.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "render/ibl/panorama.hpp"

namespace aquapool::render::ibl {

inline constexpr std::uint32_t kSourceBlock = 16;
inline constexpr double kSourceFloor = 0.25;
// The residual only feeds nine coefficients, so it is kept box-filtered (by solid
// angle) to a quarter of the panorama's size per side: SH9 of it then costs a
// sixteenth, and a 4-texel box changes band 2 by about 10⁻⁴.
inline constexpr std::uint32_t kResidualDownsample = 4;

struct BrightSource {
  Eigen::Vector3d direction;  // unit, power-weighted
  Eigen::Vector3d power;      // RGB: the excess radiance integrated over its texels
  double solid_angle = 0;     // of the equivalent cap; 0 for a single texel
};

struct SourceSplit {
  std::vector<BrightSource> sources;
  Panorama residual;  // every texel clipped to the threshold, box-filtered by kResidualDownsample
                      // (less where that does not divide the height into at least 2 rows)
  double threshold = 0;  // luminance
};

// Throws PanoramaError for a panorama that is not 2:1.
SourceSplit extract_bright_sources(const Panorama& radiance, std::uint32_t max_lights);

// The sources laid out for evaluation at many normals: structure of arrays in float, so
// the loop over them is a few multiply-adds a source that the compiler vectorizes.
class SourceLights {
 public:
  explicit SourceLights(const std::vector<BrightSource>& sources);

  // Σ over the sources of their cap irradiance at unit normal n (cap_irradiance.hpp):
  // exact while a cap is wholly above or below the horizon; where the horizon cuts it,
  // the closed form's small-cap expansion (bright_sources.cpp), which needs no inverse
  // trigonometry and no branch.
  Eigen::Vector3d irradiance(const Eigen::Vector3d& n) const;

 private:
  std::vector<float> x_, y_, z_, r_, g_, b_, sin_half_angle_, inverse_sin_half_angle_;
};

}  // namespace aquapool::render::ibl
