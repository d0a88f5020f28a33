#pragma once
// A latitude-longitude (equirectangular) HDR panorama: linear RGB radiance, width =
// 2 × height, row 0 at the zenith. render/ibl/latlong.hpp maps pixels to directions.
// load_panorama reads OpenEXR (any compression OpenEXR 3.1 reads, DWAB included) and
// Radiance .hdr (stb_image), chosen by the file's magic bytes, never its name.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/error.hpp"

namespace aquapool::render::ibl {

// The file is missing, unreadable, corrupt, truncated, or not a 2:1 panorama; the
// message starts with the path.
class PanoramaError : public RenderError {
 public:
  using RenderError::RenderError;
};

struct Panorama {
  std::uint32_t width = 0, height = 0;
  std::vector<float> rgb;  // 3 floats per pixel, rows top (zenith) to bottom (nadir)

  float at(std::uint32_t x, std::uint32_t y, std::uint32_t channel) const {
    return rgb[(static_cast<std::size_t>(y) * width + x) * 3 + channel];
  }
};

// Rec. 709 luminance of linear RGB: what the error measure and the bright-source
// threshold compare.
inline double luminance(double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }

// How many input values sanitize() replaced, by kind.
struct SanitizeReport {
  std::size_t nan = 0, positive_inf = 0, negative = 0;  // negative counts -inf too
  std::size_t total() const { return nan + positive_inf + negative; }
};

// Largest finite half float: what a +Inf radiance becomes (EXR stores halves, so no
// finite input is brighter).
inline constexpr float kMaxRadiance = 65504.0f;

// Makes every value finite and ≥ 0 so that integration never yields NaN or negative
// irradiance: NaN → 0, negative (and −Inf) → 0, +Inf → kMaxRadiance.
SanitizeReport sanitize(Panorama& panorama);

// Throws PanoramaError unless width = 2 × height, height ≥ 2, and rgb holds 3 floats a
// pixel. `what` prefixes the message.
void check_shape(const Panorama& panorama, const std::string& what);

inline constexpr std::uint32_t kMaxPanoramaWidth = 16384;

// Reads and sanitizes a panorama. Throws PanoramaError.
Panorama load_panorama(const std::filesystem::path& path, SanitizeReport* report = nullptr);

// Writes a Portable Float Map (.pfm): 32-bit float RGB, readable by common HDR tools.
// Not RGBE, whose shared 8-bit mantissa alone is up to ~0.8 % off, more than the error
// budgets the irradiance maps are checked against. Throws PanoramaError.
void write_pfm(const Panorama& panorama, const std::filesystem::path& path);

// Panoramas decoded by load_panorama in this process: tests prove with it that a scene
// which does not declare image_based_lighting loads none.
std::uint64_t panorama_load_count();

// Box-filters factor × factor blocks, weighting each pixel by its solid angle, so that
// the down-sampled map carries the same radiant power per block. Throws PanoramaError
// unless factor ≥ 1 divides the height.
Panorama downsample(const Panorama& panorama, std::uint32_t factor);

}  // namespace aquapool::render::ibl
