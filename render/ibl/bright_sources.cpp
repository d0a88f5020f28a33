#include "render/ibl/bright_sources.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <functional>
#include <numbers>

#include "render/ibl/cap_irradiance.hpp"
#include "render/ibl/latlong.hpp"

namespace aquapool::render::ibl {

namespace {

double texel_luminance(const Panorama& p, std::size_t texel) {
  return luminance(p.rgb[texel * 3], p.rgb[texel * 3 + 1], p.rgb[texel * 3 + 2]);
}

struct BlockGrid {
  std::uint32_t columns = 0, rows = 0;
  std::size_t of(std::uint32_t x, std::uint32_t y) const {
    return static_cast<std::size_t>(y / kSourceBlock) * columns + x / kSourceBlock;
  }
};

// The luminance above which at most max_lights blocks hold any texel, and never below
// kSourceFloor × the panorama's mean luminance over the sphere.
double source_threshold(const Panorama& p, const BlockGrid& grid, std::uint32_t max_lights) {
  std::vector<double> block_max(static_cast<std::size_t>(grid.columns) * grid.rows, 0.0);
  double mean = 0;
  for (std::uint32_t y = 0; y < p.height; ++y) {
    double row = 0;
    for (std::uint32_t x = 0; x < p.width; ++x) {
      const double l = texel_luminance(p, static_cast<std::size_t>(y) * p.width + x);
      row += l;
      double& m = block_max[grid.of(x, y)];
      m = std::max(m, l);
    }
    mean += row * texel_solid_angle(y, p.width, p.height);
  }
  const double floor = kSourceFloor * mean / (4 * std::numbers::pi);
  if (block_max.size() <= max_lights) return floor;
  std::nth_element(block_max.begin(), block_max.begin() + max_lights, block_max.end(), std::greater<>());
  return std::max(floor, block_max[max_lights]);
}

// The largest factor of at most kResidualDownsample that divides the height and leaves
// at least two rows (check_shape).
std::uint32_t residual_factor(std::uint32_t height) {
  std::uint32_t f = kResidualDownsample;
  while (f > 1 && (height % f != 0 || height / f < 2)) f /= 2;
  return f;
}

}  // namespace

SourceSplit extract_bright_sources(const Panorama& radiance, std::uint32_t max_lights) {
  check_shape(radiance, "extract_bright_sources");
  const BlockGrid grid{(radiance.width + kSourceBlock - 1) / kSourceBlock,
                       (radiance.height + kSourceBlock - 1) / kSourceBlock};
  const std::uint32_t f = residual_factor(radiance.height);
  // f is a power of two: a shift, not a division per texel.
  const std::uint32_t shift = static_cast<std::uint32_t>(std::countr_zero(f));
  SourceSplit split{{}, Panorama{radiance.width / f, radiance.height / f, {}}, source_threshold(radiance, grid, max_lights)};
  // Σ Ω·L of the clipped texels per residual texel; divided by its solid angle below.
  std::vector<double> clipped(static_cast<std::size_t>(split.residual.width) * split.residual.height * 3, 0.0);
  struct Gathered {
    Eigen::Vector3d power = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    double weight = 0;
  };
  std::vector<Gathered> blocks(static_cast<std::size_t>(grid.columns) * grid.rows);
  // Directions from per-column sines and cosines (as project_sh9 does): most texels of
  // a panorama can be above a low threshold, and four trig calls each would cost more
  // than the SH projection.
  std::vector<double> sin_phi(radiance.width), cos_phi(radiance.width);
  for (std::uint32_t x = 0; x < radiance.width; ++x) {
    const double phi = 2 * std::numbers::pi * (x + 0.5) / radiance.width - std::numbers::pi;
    sin_phi[x] = std::sin(phi);
    cos_phi[x] = std::cos(phi);
  }
  for (std::uint32_t y = 0; y < radiance.height; ++y) {
    const double omega = texel_solid_angle(y, radiance.width, radiance.height);
    const double theta = std::numbers::pi * (y + 0.5) / radiance.height;
    const double sin_theta = std::sin(theta), cos_theta = std::cos(theta);
    double* clipped_row = &clipped[static_cast<std::size_t>(y >> shift) * split.residual.width * 3];
    for (std::uint32_t x = 0; x < radiance.width; ++x) {
      const std::size_t texel = static_cast<std::size_t>(y) * radiance.width + x;
      const float* v = &radiance.rgb[texel * 3];
      double* out = clipped_row + static_cast<std::size_t>(x >> shift) * 3;
      const double l = texel_luminance(radiance, texel);
      if (!(l > split.threshold)) {
        for (std::size_t c = 0; c < 3; ++c) out[c] += omega * v[c];
        continue;
      }
      // Clipping by luminance keeps the texel's colour in both parts.
      const double kept = split.threshold / l;
      Eigen::Vector3d excess;
      for (std::size_t c = 0; c < 3; ++c) {
        excess[static_cast<Eigen::Index>(c)] = v[c] * (1 - kept);
        out[c] += omega * v[c] * kept;
      }
      Gathered& block = blocks[grid.of(x, y)];
      const double w = omega * (l - split.threshold);
      block.power += omega * excess;
      block.moment += w * Eigen::Vector3d(sin_theta * sin_phi[x], cos_theta, -sin_theta * cos_phi[x]);
      block.weight += w;
    }
  }
  split.residual.rgb.resize(clipped.size());
  for (std::uint32_t y = 0; y < split.residual.height; ++y) {
    const double omega = texel_solid_angle(y, split.residual.width, split.residual.height);
    for (std::size_t i = 0; i < static_cast<std::size_t>(split.residual.width) * 3; ++i) {
      const std::size_t k = static_cast<std::size_t>(y) * split.residual.width * 3 + i;
      split.residual.rgb[k] = static_cast<float>(clipped[k] / omega);
    }
  }
  for (const Gathered& block : blocks) {
    if (!(block.weight > 0)) continue;
    const double resultant = std::min(1.0, block.moment.norm() / block.weight);
    split.sources.push_back({block.moment.normalized(), block.power, 4 * std::numbers::pi * (1 - resultant)});
  }
  return split;
}

namespace {

// Lights are evaluated kLanes at a time, so the loop body is straight-line code the
// compiler turns into vector instructions (a loop of unknown length it does not, at -O2).
constexpr std::size_t kLanes = 8;

// The horizon term of a small cap: where the horizon cuts a cap of half-angle α whose
// axis has cosine c = ±a·sin α with the normal (a < 1), cap_irradiance exceeds the point
// term π sin²α·max(0, c) by π sin²α · sin α · h(a), up to O(α²) relative, with
//   h(a) = ((2/3)(1 − a²)^{3/2} − a (acos a − a √(1 − a²))) / π,
// the part of a unit disc beyond a chord at distance a, weighted by the distance to it.
// h is fitted as (1 − a)² times a quartic in (1 − a), within 1.2 % of h(0) = 2/(3π);
// the lights' caps are at most a few degrees, so that is about 10⁻⁴ of a light's power.
// CapIrradianceTest holds the whole evaluation to the closed form.
float horizon_term(float a) {
  const float e = 1 - a;
  return e * e * (0.0244081f + e * (0.5750152f + e * (-1.0485064f + e * (1.0999235f - 0.4410618f * e))));
}

}  // namespace

SourceLights::SourceLights(const std::vector<BrightSource>& sources) {
  const std::size_t padded = (sources.size() + kLanes - 1) / kLanes * kLanes;
  for (auto* v : {&x_, &y_, &z_, &r_, &g_, &b_, &sin_half_angle_, &inverse_sin_half_angle_}) v->assign(padded, 0.0f);
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const BrightSource& s = sources[i];
    const double s2 = cap_sin_squared(s.solid_angle);
    // A cap wholly above the horizon gives π sin²α · L · cos β with L = power / Ω; a
    // point (Ω = 0) gives power · cos β, the limit.
    const Eigen::Vector3d power = s.solid_angle > 0 ? Eigen::Vector3d(std::numbers::pi * s2 / s.solid_angle * s.power)
                                                    : s.power;
    const double sin_half = std::sqrt(s2);
    x_[i] = static_cast<float>(s.direction.x());
    y_[i] = static_cast<float>(s.direction.y());
    z_[i] = static_cast<float>(s.direction.z());
    r_[i] = static_cast<float>(power.x());
    g_[i] = static_cast<float>(power.y());
    b_[i] = static_cast<float>(power.z());
    sin_half_angle_[i] = static_cast<float>(sin_half);
    // A point has no horizon term: a = 0 there, and sin α = 0 multiplies h(0) away.
    inverse_sin_half_angle_[i] = sin_half > 0 ? static_cast<float>(1 / sin_half) : 0.0f;
  }
}

Eigen::Vector3d SourceLights::irradiance(const Eigen::Vector3d& n) const {
  const float nx = static_cast<float>(n.x()), ny = static_cast<float>(n.y()), nz = static_cast<float>(n.z());
  // kLanes partial sums per channel: float addition is not associative, so one running
  // sum would be one chain of dependent adds. The padding lights have no power.
  std::array<float, kLanes> sr{}, sg{}, sb{};
  for (std::size_t i = 0; i < x_.size(); i += kLanes) {
    for (std::size_t k = 0; k < kLanes; ++k) {
      const std::size_t j = i + k;
      // max and min through fabs: a comparison would be a branch (IEEE NaN and -0
      // rules keep the compiler from a vector max), fabs is a mask.
      const float cosine = nx * x_[j] + ny * y_[j] + nz * z_[j];
      const float scaled = std::fabs(cosine) * inverse_sin_half_angle_[j];
      const float a = 0.5f * (1 + scaled - std::fabs(1 - scaled));  // min(1, scaled)
      const float weight = 0.5f * (cosine + std::fabs(cosine)) + sin_half_angle_[j] * horizon_term(a);
      sr[k] += weight * r_[j];
      sg[k] += weight * g_[j];
      sb[k] += weight * b_[j];
    }
  }
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < kLanes; ++k) e += Eigen::Vector3d(sr[k], sg[k], sb[k]);
  return e;
}

}  // namespace aquapool::render::ibl
