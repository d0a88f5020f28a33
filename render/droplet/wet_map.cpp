#include "render/droplet/wet_map.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/error.hpp"

namespace aquapool::render::droplet {

WetMap::WetMap(std::uint32_t width, std::uint32_t height, std::uint32_t dry_ticks)
    : width_(width), height_(height), dry_ticks_(dry_ticks), wet_since_(std::size_t{width} * height, 0) {
  if (width == 0 || height == 0) throw SceneError("wet map: size must be at least 1x1");
  if (dry_ticks == 0) throw SceneError("wet map: dry_ticks must be >= 1");
}

void WetMap::mark(Eigen::Vector2d st, double radius_m, Eigen::Vector2d plane_size_m, std::uint64_t tick) {
  const double cx = st.x() * width_, cy = st.y() * height_;
  const double rx = radius_m / plane_size_m.x() * width_, ry = radius_m / plane_size_m.y() * height_;
  const auto lo = [](double v) { return static_cast<std::int64_t>(std::floor(v)); };
  const std::int64_t x0 = std::max<std::int64_t>(0, lo(cx - rx)), x1 = std::min<std::int64_t>(width_ - 1, lo(cx + rx));
  const std::int64_t y0 = std::max<std::int64_t>(0, lo(cy - ry)), y1 = std::min<std::int64_t>(height_ - 1, lo(cy + ry));
  for (std::int64_t y = y0; y <= y1; ++y) {
    const double dy = (static_cast<double>(y) + 0.5 - cy) / ry;
    for (std::int64_t x = x0; x <= x1; ++x) {
      const double dx = (static_cast<double>(x) + 0.5 - cx) / rx;
      if (dx * dx + dy * dy > 1.0) continue;
      auto& since = wet_since_[static_cast<std::size_t>(y) * width_ + static_cast<std::size_t>(x)];
      since = std::max(since, tick + 1);
    }
  }
}

void WetMap::wetness(std::uint64_t tick, std::vector<std::uint8_t>& out) const {
  out.resize(wet_since_.size());
  const double scale = 255.0 / dry_ticks_;
  std::transform(wet_since_.begin(), wet_since_.end(), out.begin(), [&](std::uint64_t since) -> std::uint8_t {
    if (since == 0 || since > tick + 1) return 0;
    const std::uint64_t age = tick + 1 - since;
    if (age >= dry_ticks_) return 0;
    return static_cast<std::uint8_t>(std::lround(static_cast<double>(dry_ticks_ - age) * scale));
  });
}

void WetMap::clear() { std::fill(wet_since_.begin(), wet_since_.end(), 0); }

}  // namespace aquapool::render::droplet
