#include "render/ibl/latlong.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aquapool::render::ibl {

namespace {
constexpr double kPi = std::numbers::pi;
}

Eigen::Vector3d texel_direction(std::uint32_t x, std::uint32_t y, std::uint32_t width, std::uint32_t height) {
  const double theta = kPi * (y + 0.5) / height;
  const double phi = 2 * kPi * (x + 0.5) / width - kPi;
  return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

double texel_solid_angle(std::uint32_t y, std::uint32_t width, std::uint32_t height) {
  const double top = kPi * y / height, bottom = kPi * (y + 1) / height;
  return 2 * kPi / width * (std::cos(top) - std::cos(bottom));
}

Eigen::Vector2d direction_to_uv(const Eigen::Vector3d& direction) {
  const double length = direction.norm();
  if (!(length > 0)) return {0.5, 0.0};
  const Eigen::Vector3d d = direction / length;
  const double theta = std::acos(std::clamp(d.y(), -1.0, 1.0));
  const double phi = std::atan2(d.x(), -d.z());
  return {(phi + kPi) / (2 * kPi), theta / kPi};
}

Eigen::Vector3d row_mean(const Panorama& map, std::uint32_t y) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::uint32_t x = 0; x < map.width; ++x) sum += Eigen::Vector3d(map.at(x, y, 0), map.at(x, y, 1), map.at(x, y, 2));
  return sum / map.width;
}

namespace {

// Bilinear in u (wrapping) and v between rows y0 and y0 + 1 (clamped), at weight ty.
Eigen::Vector3d texel_mix(const Panorama& map, double fx, long y0, double ty) {
  const double x0f = std::floor(fx), tx = fx - x0f;
  const auto w = static_cast<long>(map.width), h = static_cast<long>(map.height);
  const auto wrap = [w](long x) { return static_cast<std::uint32_t>(((x % w) + w) % w); };
  const auto clamp_row = [h](long y) { return static_cast<std::uint32_t>(std::clamp(y, 0L, h - 1)); };
  const long x0 = static_cast<long>(x0f);
  const std::uint32_t xa = wrap(x0), xb = wrap(x0 + 1), ya = clamp_row(y0), yb = clamp_row(y0 + 1);
  Eigen::Vector3d result;
  for (std::uint32_t c = 0; c < 3; ++c) {
    const double top = (1 - tx) * map.at(xa, ya, c) + tx * map.at(xb, ya, c);
    const double bottom = (1 - tx) * map.at(xa, yb, c) + tx * map.at(xb, yb, c);
    result[c] = (1 - ty) * top + ty * bottom;
  }
  return result;
}

}  // namespace

Eigen::Vector3d sample_bilinear(const Panorama& map, const Eigen::Vector3d& direction) {
  const Eigen::Vector2d uv = direction_to_uv(direction);
  const double fx = uv.x() * map.width - 0.5, fy = uv.y() * map.height - 0.5;
  const double edge = 0.5 / map.height;
  if (uv.y() < edge) {
    return row_mean(map, 0) + (texel_mix(map, fx, 0, 0) - row_mean(map, 0)) * (uv.y() / edge);
  }
  if (uv.y() > 1 - edge) {
    const std::uint32_t last = map.height - 1;
    return row_mean(map, last) + (texel_mix(map, fx, last, 0) - row_mean(map, last)) * ((1 - uv.y()) / edge);
  }
  const double y0f = std::floor(fy);
  return texel_mix(map, fx, static_cast<long>(y0f), fy - y0f);
}

}  // namespace aquapool::render::ibl
