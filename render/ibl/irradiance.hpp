#pragma once
// The diffuse (irradiance) map of a radiance panorama: for every normal N (a texel of a
// lat-long map) E(N) = ∫ L(ω) max(0, N·ω) dω over the sphere, each radiance texel
// weighted by its exact solid angle. A constant environment L gives E = π·L. Methods,
// each an accuracy knob whose cost and error aquapool-bench ibl measures:
//   brute        every radiance texel for every normal (the reference), O(W_out² · W_in²)
//   downsampled  brute over the radiance map box-filtered by `downsample`
//   sh9          9 spherical-harmonic coefficients (Ramamoorthi & Hanrahan 2001),
//                O(W_in² + W_out²); ringing below zero is clamped to 0 (see sh9.hpp)
//   sh9_lights   the `max_lights` brightest blocks taken out as cap lights integrated
//                in closed form, SH9 of the rest (bright_sources.hpp),
//                O(W_in² + W_out² · max_lights)
//   monte_carlo  `samples` cosine-weighted directions per normal, bilinear lookups,
//                deterministic for a given seed
// The map is RGB irradiance, width × width/2 texels, in the convention of latlong.hpp.

#include <cstdint>
#include <string>
#include <string_view>

#include "render/ibl/panorama.hpp"

namespace aquapool::render::ibl {

enum class IrradianceMethod { Brute, Downsampled, Sh9, MonteCarlo, Sh9Lights };

struct IrradianceSettings {
  IrradianceMethod method = IrradianceMethod::Sh9;
  std::uint32_t width = 64;       // of the irradiance map; its height is width / 2
  std::uint32_t downsample = 4;   // Downsampled only
  std::uint32_t samples = 256;    // MonteCarlo only
  std::uint64_t seed = 1;         // MonteCarlo only
  std::uint32_t max_lights = 1024;  // Sh9Lights only
};

inline constexpr std::uint32_t kMaxIrradianceWidth = 1024;
inline constexpr std::uint32_t kMaxMonteCarloSamples = 1u << 20;
inline constexpr std::uint32_t kMaxSourceLights = 4096;

// "brute", "downsampled", "sh9", "monte_carlo", "sh9_lights".
std::string_view method_name(IrradianceMethod method);
// Throws std::invalid_argument naming the known methods.
IrradianceMethod parse_method(std::string_view name);
// The settings that change the result, as one token: "sh9-w64", "monte_carlo-w64-n256-s1",
// "sh9_lights-w64-l64".
std::string settings_key(const IrradianceSettings& settings);
// Throws PanoramaError for a width that is odd, < 2 or > kMaxIrradianceWidth, a
// sample count outside 1..kMaxMonteCarloSamples or a light count above kMaxSourceLights.
void check_settings(const IrradianceSettings& settings);

// Throws PanoramaError for bad settings or a panorama that is not 2:1.
Panorama compute_irradiance(const Panorama& radiance, const IrradianceSettings& settings);

}  // namespace aquapool::render::ibl
