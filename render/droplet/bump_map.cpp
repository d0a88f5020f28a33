#include "render/droplet/bump_map.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/error.hpp"

namespace aquapool::render::droplet {

namespace {

// Destination texel (x, y) of a dw × dh resampling of the sw × sh source.
float resample_value(const std::vector<float>& src, std::uint32_t sw, std::uint32_t sh, std::uint32_t dw,
                     std::uint32_t dh, std::uint32_t x, std::uint32_t y) {
  const double fx = static_cast<double>(sw) / dw, fy = static_cast<double>(sh) / dh;
  auto at = [&](std::int64_t ix, std::int64_t iy) {
    ix = std::clamp<std::int64_t>(ix, 0, sw - 1);
    iy = std::clamp<std::int64_t>(iy, 0, sh - 1);
    return static_cast<double>(src[static_cast<std::size_t>(iy) * sw + static_cast<std::size_t>(ix)]);
  };
  if (fx > 1.0 || fy > 1.0) {  // shrinking: the mean of the source texels whose centres fall inside
    const auto x0 = static_cast<std::int64_t>(std::floor(x * fx)), y0 = static_cast<std::int64_t>(std::floor(y * fy));
    const auto x1 = std::max(x0 + 1, static_cast<std::int64_t>(std::floor((x + 1) * fx)));
    const auto y1 = std::max(y0 + 1, static_cast<std::int64_t>(std::floor((y + 1) * fy)));
    double sum = 0;
    for (auto iy = y0; iy < y1; ++iy)
      for (auto ix = x0; ix < x1; ++ix) sum += at(ix, iy);
    return static_cast<float>(sum / static_cast<double>((x1 - x0) * (y1 - y0)));
  }
  const double sx = (x + 0.5) * fx - 0.5, sy = (y + 0.5) * fy - 0.5;
  const auto ix = static_cast<std::int64_t>(std::floor(sx)), iy = static_cast<std::int64_t>(std::floor(sy));
  const double ax = sx - static_cast<double>(ix), ay = sy - static_cast<double>(iy);
  return static_cast<float>((1 - ay) * ((1 - ax) * at(ix, iy) + ax * at(ix + 1, iy)) +
                            ay * ((1 - ax) * at(ix, iy + 1) + ax * at(ix + 1, iy + 1)));
}

}  // namespace

BumpMap::BumpMap(std::uint32_t width, std::uint32_t height, std::vector<float> heights_m, Eigen::Vector2d size_m)
    : width_(width), height_(height), heights_(std::move(heights_m)), size_m_(size_m) {
  if (width_ < 2 || height_ < 2) {
    throw SceneError("bump map: needs at least 2x2 texels, got " + std::to_string(width_) + "x" +
                     std::to_string(height_));
  }
  if (heights_.size() != std::size_t{width_} * height_) {
    throw SceneError("bump map: " + std::to_string(heights_.size()) + " heights for " + std::to_string(width_) + "x" +
                     std::to_string(height_) + " texels");
  }
  if (!std::isfinite(size_m_.x()) || !std::isfinite(size_m_.y()) || size_m_.x() <= 0 || size_m_.y() <= 0) {
    throw SceneError("bump map: plane size must be finite and > 0");
  }
  if (!std::all_of(heights_.begin(), heights_.end(), [](float h) { return std::isfinite(h); })) {
    throw SceneError("bump map: heights must be finite");
  }
  // Central differences inside, one-sided at the borders: every texel has a slope, and
  // the borders' normals are as well defined as the middle's.
  const double dx = size_m_.x() / width_, dy = size_m_.y() / height_;
  normals_.resize(heights_.size());
  for (std::uint32_t y = 0; y < height_; ++y) {
    const std::uint32_t y0 = y == 0 ? 0 : y - 1, y1 = y + 1 == height_ ? y : y + 1;
    for (std::uint32_t x = 0; x < width_; ++x) {
      const std::uint32_t x0 = x == 0 ? 0 : x - 1, x1 = x + 1 == width_ ? x : x + 1;
      const double hx = (heights_[index(x1, y)] - heights_[index(x0, y)]) / ((x1 - x0) * dx);
      const double hy = (heights_[index(x, y1)] - heights_[index(x, y0)]) / ((y1 - y0) * dy);
      normals_[index(x, y)] = Eigen::Vector3d(-hx, -hy, 1.0).normalized().cast<float>();
    }
  }
}

BumpMap BumpMap::from_luminance(const Luminance& luminance, std::uint32_t resolution, double bump_height_m,
                                Eigen::Vector2d size_m) {
  if (luminance.width == 0 || luminance.height == 0) throw SceneError("bump map: the texture is empty");
  if (luminance.values.size() != std::size_t{luminance.width} * luminance.height) {
    throw SceneError("bump map: " + std::to_string(luminance.values.size()) + " luminance values for a " +
                     std::to_string(luminance.width) + " x " + std::to_string(luminance.height) + " texture");
  }
  if (resolution < 2) throw SceneError("bump map: resolution must be >= 2, got " + std::to_string(resolution));
  if (!std::isfinite(bump_height_m) || bump_height_m < 0) {
    throw SceneError("bump map: bump height must be finite and >= 0");
  }
  const std::uint32_t w = resolution;
  const auto h = std::max<std::uint32_t>(
      2, static_cast<std::uint32_t>(std::lround(static_cast<double>(resolution) * luminance.height / luminance.width)));
  std::vector<float> heights(std::size_t{w} * h);
  for (std::uint32_t y = 0; y < h; ++y) {
    for (std::uint32_t x = 0; x < w; ++x) {
      heights[std::size_t{y} * w + x] =
          static_cast<float>(bump_height_m) * resample_value(luminance.values, luminance.width, luminance.height, w, h, x, y);
    }
  }
  return BumpMap(w, h, std::move(heights), size_m);
}

Eigen::Vector3d BumpMap::normal(double s, double t) const {
  const double fx = std::clamp(s * width_ - 0.5, 0.0, width_ - 1.0);
  const double fy = std::clamp(t * height_ - 0.5, 0.0, height_ - 1.0);
  const auto x0 = static_cast<std::uint32_t>(fx), y0 = static_cast<std::uint32_t>(fy);
  const std::uint32_t x1 = std::min(x0 + 1, width_ - 1), y1 = std::min(y0 + 1, height_ - 1);
  const double ax = fx - x0, ay = fy - y0;
  const Eigen::Vector3d n = (1 - ay) * ((1 - ax) * normal_at(x0, y0).cast<double>() + ax * normal_at(x1, y0).cast<double>()) +
                            ay * ((1 - ax) * normal_at(x0, y1).cast<double>() + ax * normal_at(x1, y1).cast<double>());
  // Neighbouring normals all have z > 0, so their blend cannot vanish.
  return n.normalized();
}

Eigen::Vector3d BumpMap::footprint_normal(double s, double t, double radius_m, std::uint32_t k) const {
  if (k <= 1 || radius_m <= 0) return normal(s, t);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::uint32_t j = 0; j < k; ++j) {
    for (std::uint32_t i = 0; i < k; ++i) {
      const double u = (2.0 * i / (k - 1) - 1.0), v = (2.0 * j / (k - 1) - 1.0);
      if (u * u + v * v > 1.0 + 1e-12) continue;
      sum += normal(s + u * radius_m / size_m_.x(), t + v * radius_m / size_m_.y());
    }
  }
  return sum.normalized();
}

}  // namespace aquapool::render::droplet
