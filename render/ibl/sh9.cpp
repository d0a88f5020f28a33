#include "render/ibl/sh9.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "render/ibl/latlong.hpp"

namespace aquapool::render::ibl {

namespace {

constexpr double kPi = std::numbers::pi;

// Real spherical harmonics Y_00 … Y_22 at a unit direction.
std::array<double, 9> basis(const Eigen::Vector3d& d) {
  const double x = d.x(), y = d.y(), z = d.z();
  return {0.282095,
          0.488603 * y, 0.488603 * z, 0.488603 * x,
          1.092548 * x * y, 1.092548 * y * z, 0.315392 * (3 * z * z - 1), 1.092548 * x * z,
          0.546274 * (x * x - y * y)};
}

// Â_l of the clamped cosine, per coefficient.
constexpr std::array<double, 9> kBandFactor{kPi,
                                            2 * kPi / 3, 2 * kPi / 3, 2 * kPi / 3,
                                            kPi / 4, kPi / 4, kPi / 4, kPi / 4, kPi / 4};

}  // namespace

// Directions from per-row and per-column sines and cosines (the same values as
// texel_direction), so the projection costs multiply-adds, not four trig calls a texel.
Sh9 project_sh9(const Panorama& radiance) {
  const std::uint32_t w = radiance.width, h = radiance.height;
  std::vector<double> sin_phi(w), cos_phi(w);
  for (std::uint32_t x = 0; x < w; ++x) {
    const double phi = 2 * kPi * (x + 0.5) / w - kPi;
    sin_phi[x] = std::sin(phi);
    cos_phi[x] = std::cos(phi);
  }
  Sh9 sum;
  sum.fill(Eigen::Vector3d::Zero());
  for (std::uint32_t y = 0; y < h; ++y) {
    const double theta = kPi * (y + 0.5) / h, sin_theta = std::sin(theta), cos_theta = std::cos(theta);
    const double weight = texel_solid_angle(y, w, h);
    std::array<Eigen::Vector3d, 9> row;
    row.fill(Eigen::Vector3d::Zero());
    for (std::uint32_t x = 0; x < w; ++x) {
      const Eigen::Vector3d l(radiance.at(x, y, 0), radiance.at(x, y, 1), radiance.at(x, y, 2));
      const auto yl = basis({sin_theta * sin_phi[x], cos_theta, -sin_theta * cos_phi[x]});
      for (std::size_t k = 0; k < 9; ++k) row[k] += yl[k] * l;
    }
    for (std::size_t k = 0; k < 9; ++k) sum[k] += weight * row[k];
  }
  return sum;
}

Eigen::Vector3d evaluate_sh9_irradiance(const Sh9& coefficients, const Eigen::Vector3d& n, bool* clamped) {
  const auto yl = basis(n);
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < 9; ++k) e += (kBandFactor[k] * yl[k]) * coefficients[k];
  const bool negative = (e.array() < 0).any();
  if (clamped) *clamped = negative;
  return e.cwiseMax(0.0);
}

}  // namespace aquapool::render::ibl
