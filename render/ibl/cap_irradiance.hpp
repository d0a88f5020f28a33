#pragma once
// The irradiance a uniformly bright spherical cap gives a surface, in closed form: the
// clamped cosine max(0, N·ω) integrated over the cap. A cap of half-angle α whose axis
// makes the angle β with the normal gives, per unit radiance,
//   π sin²α cos β                                   when the cap is wholly above the horizon,
//   0                                               when it is wholly below,
//   (cos β acos y − x sin β √(1 − y²)) sin²α + atan(sin β √(1 − y²) / x)   in between,
// with x = cot α and y = −x cot β (Snyder, "Area light sources for real-time graphics",
// 1996). The bright sources taken out of a panorama (bright_sources.hpp) are lit by it:
// exactly where a cap is wholly above or below the horizon, and by its small-cap
// expansion where the horizon cuts it (CapIrradianceTest holds the one to the other).

namespace aquapool::render::ibl {

// E / L for a cap of sin²α = sin_squared_half_angle in [0, 1] whose axis has cosine
// `cos_to_axis` with the normal. Never negative.
float cap_irradiance(float cos_to_axis, float sin_squared_half_angle);

// The sin²α of a cap of the given solid angle Ω = 2π(1 − cos α); a cap wider than a
// hemisphere (Ω > 2π) counts as the hemisphere.
double cap_sin_squared(double solid_angle);

}  // namespace aquapool::render::ibl
