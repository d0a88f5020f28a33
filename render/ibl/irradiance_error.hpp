#pragma once
// How far an irradiance map is from a reference map of the same size: the relative
// luminance error |E − E_ref| / E_ref per normal (texel), weighted by each texel's
// solid angle for the mean and the RMS, and its worst texel. Normals where the
// reference is 0 (a panorama black on one side) have no relative error and are left
// out. The error budget (method_picker.hpp) and aquapool-bench ibl both measure this.

#include "render/ibl/panorama.hpp"

namespace aquapool::render::ibl {

struct IrradianceError {
  double mean = 0, rms = 0, max = 0;  // fractions: 0.01 is 1 %
};

// Throws PanoramaError when the two maps differ in size.
IrradianceError relative_error(const Panorama& map, const Panorama& reference);

}  // namespace aquapool::render::ibl
