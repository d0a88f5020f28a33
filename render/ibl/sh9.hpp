#pragma once
// Irradiance from 9 real spherical-harmonic coefficients of the radiance (bands 0–2),
// Ramamoorthi & Hanrahan, "An efficient representation for irradiance environment
// maps" (SIGGRAPH 2001): E(N) = Σ Â_l L_lm Y_lm(N) with Â = π, 2π/3, π/4. The
// truncation rings: a small bright source gives negative E on the side facing away
// from it. evaluate() clamps each channel at 0 (irradiance is never negative) and says
// how often it had to.

#include <array>

#include <Eigen/Core>

#include "render/ibl/panorama.hpp"

namespace aquapool::render::ibl {

// Coefficients L_lm, index l² + l + m, RGB each.
using Sh9 = std::array<Eigen::Vector3d, 9>;

// ∫ L(ω) Y_lm(ω) dω over the texels, each weighted by its solid angle.
Sh9 project_sh9(const Panorama& radiance);

// Irradiance at unit normal n, each channel clamped at 0; *clamped (if given) is set
// when any channel was negative before the clamp.
Eigen::Vector3d evaluate_sh9_irradiance(const Sh9& coefficients, const Eigen::Vector3d& n, bool* clamped = nullptr);

}  // namespace aquapool::render::ibl
