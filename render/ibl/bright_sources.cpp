#include "render/ibl/bright_sources.hpp"

#include <algorithm>
#include <array>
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

}  // namespace

SourceSplit extract_bright_sources(const Panorama& radiance, std::uint32_t max_lights) {
  check_shape(radiance, "extract_bright_sources");
  const BlockGrid grid{(radiance.width + kSourceBlock - 1) / kSourceBlock,
                       (radiance.height + kSourceBlock - 1) / kSourceBlock};
  SourceSplit split{{}, radiance, source_threshold(radiance, grid, max_lights)};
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
    for (std::uint32_t x = 0; x < radiance.width; ++x) {
      const std::size_t texel = static_cast<std::size_t>(y) * radiance.width + x;
      const double l = texel_luminance(radiance, texel);
      if (!(l > split.threshold)) continue;
      // Clipping by luminance keeps the texel's colour in both parts.
      const double kept = split.threshold / l;
      Eigen::Vector3d excess;
      for (std::size_t c = 0; c < 3; ++c) {
        float& v = split.residual.rgb[texel * 3 + c];
        excess[static_cast<Eigen::Index>(c)] = v * (1 - kept);
        v = static_cast<float>(v * kept);
      }
      Gathered& block = blocks[grid.of(x, y)];
      const double w = omega * (l - split.threshold);
      block.power += omega * excess;
      block.moment += w * Eigen::Vector3d(sin_theta * sin_phi[x], cos_theta, -sin_theta * cos_phi[x]);
      block.weight += w;
    }
  }
  for (const Gathered& block : blocks) {
    if (!(block.weight > 0)) continue;
    const double resultant = std::min(1.0, block.moment.norm() / block.weight);
    split.sources.push_back({block.moment.normalized(), block.power, 4 * std::numbers::pi * (1 - resultant)});
  }
  return split;
}

SourceLights::SourceLights(const std::vector<BrightSource>& sources) {
  for (auto* v : {&x_, &y_, &z_, &r_, &g_, &b_, &sin_squared_, &sin_half_angle_}) v->reserve(sources.size());
  for (const BrightSource& s : sources) {
    const double s2 = cap_sin_squared(s.solid_angle);
    // A cap wholly above the horizon gives π sin²α · L · cos β with L = power / Ω; a
    // point (Ω = 0) gives power · cos β, the limit.
    const Eigen::Vector3d power = s.solid_angle > 0 ? Eigen::Vector3d(std::numbers::pi * s2 / s.solid_angle * s.power)
                                                    : s.power;
    const double sin_half = std::sqrt(s2);
    x_.push_back(static_cast<float>(s.direction.x()));
    y_.push_back(static_cast<float>(s.direction.y()));
    z_.push_back(static_cast<float>(s.direction.z()));
    r_.push_back(static_cast<float>(power.x()));
    g_.push_back(static_cast<float>(power.y()));
    b_.push_back(static_cast<float>(power.z()));
    sin_squared_.push_back(static_cast<float>(s2));
    sin_half_angle_.push_back(static_cast<float>(sin_half));
  }
}

Eigen::Vector3d SourceLights::irradiance(const Eigen::Vector3d& n) const {
  const float nx = static_cast<float>(n.x()), ny = static_cast<float>(n.y()), nz = static_cast<float>(n.z());
  const std::size_t count = x_.size();
  // Four partial sums per channel: float addition is not associative, so one running
  // sum would be one chain of dependent adds.
  constexpr std::size_t kLanes = 4;
  std::array<float, kLanes> sr{}, sg{}, sb{};
  for (std::size_t i = 0; i < count; ++i) {
    const float cosine = nx * x_[i] + ny * y_[i] + nz * z_[i];
    float weight = std::max(0.0f, cosine);
    // The few caps the horizon cuts (about 3 % of the pairs on the Blender panoramas)
    // take the closed form, per unit of the power the point term weighs.
    if (std::abs(cosine) < sin_half_angle_[i]) {
      weight = cap_irradiance(cosine, sin_squared_[i]) / (std::numbers::pi_v<float> * sin_squared_[i]);
    }
    sr[i % kLanes] += weight * r_[i];
    sg[i % kLanes] += weight * g_[i];
    sb[i % kLanes] += weight * b_[i];
  }
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < kLanes; ++k) e += Eigen::Vector3d(sr[k], sg[k], sb[k]);
  return e;
}

}  // namespace aquapool::render::ibl
