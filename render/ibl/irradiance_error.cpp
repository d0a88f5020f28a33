#include "render/ibl/irradiance_error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/ibl/latlong.hpp"

namespace aquapool::render::ibl {

IrradianceError relative_error(const Panorama& map, const Panorama& reference) {
  if (map.width != reference.width || map.height != reference.height) {
    throw PanoramaError("relative_error: map of " + std::to_string(map.width) + "x" + std::to_string(map.height) +
                        " against a reference of " + std::to_string(reference.width) + "x" +
                        std::to_string(reference.height));
  }
  double sum = 0, sum_squares = 0, weight = 0, worst = 0;
  for (std::uint32_t y = 0; y < map.height; ++y) {
    const double w = texel_solid_angle(y, map.width, map.height);
    for (std::uint32_t x = 0; x < map.width; ++x) {
      const double ref = luminance(reference.at(x, y, 0), reference.at(x, y, 1), reference.at(x, y, 2));
      if (!(ref > 0)) continue;
      const double e = std::abs(luminance(map.at(x, y, 0), map.at(x, y, 1), map.at(x, y, 2)) - ref) / ref;
      sum += w * e;
      sum_squares += w * e * e;
      weight += w;
      worst = std::max(worst, e);
    }
  }
  if (!(weight > 0)) return {};
  return {sum / weight, std::sqrt(sum_squares / weight), worst};
}

}  // namespace aquapool::render::ibl
