#include "render/ibl/cap_irradiance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aquapool::render::ibl {

float cap_irradiance(float cos_to_axis, float sin_squared_half_angle) {
  constexpr float kPi = std::numbers::pi_v<float>;
  const float c = std::clamp(cos_to_axis, -1.0f, 1.0f);
  const float s2 = std::clamp(sin_squared_half_angle, 0.0f, 1.0f);
  // Wholly above the horizon: the cap's vector irradiance is its axis times π sin²α.
  if (c * c >= s2) return c > 0 ? kPi * s2 * c : 0.0f;
  // A cap this wide (α ≥ 90°) is not a light source any extraction makes; its straddling
  // formula divides by cot α = 0, so integrate the hemisphere it covers instead.
  if (s2 >= 1.0f) return kPi * (1 + c) / 2;
  const float sin_to_axis = std::sqrt(std::max(0.0f, 1 - c * c));
  const float x = std::sqrt(1 / s2 - 1);
  const float y = std::clamp(-x * c / sin_to_axis, -1.0f, 1.0f);
  const float root = sin_to_axis * std::sqrt(1 - y * y);
  return std::max(0.0f, (c * std::acos(y) - x * root) * s2 + std::atan(root / x));
}

double cap_sin_squared(double solid_angle) {
  const double cos_half_angle = std::max(0.0, 1 - solid_angle / (2 * std::numbers::pi));
  return std::clamp(1 - cos_half_angle * cos_half_angle, 0.0, 1.0);
}

}  // namespace aquapool::render::ibl
