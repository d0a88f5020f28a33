#include "render/snow/cover.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aquapool::render::snow {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("snow cover " + what);
}

std::uint32_t intervals(double size, double cell, bool even) {
  const double across = std::max(1.0, std::round(size / cell));
  // Checked before the conversion, which would overflow for a huge ratio.
  require(across < static_cast<double>(kMaxCoverPoints),
          "needs " + std::to_string(across) + " cells across; the cell size is too small");
  auto n = static_cast<std::uint32_t>(across);
  if (even && n % 2 == 1) ++n;
  return n;
}

// Distance from (x, z) to a wall segment's line, if the point lies along the segment.
std::optional<double> distance_to(const Wall& wall, const CoverSpec& s, double x, double z) {
  const bool along_x = wall.side == Side::MinZ || wall.side == Side::MaxZ;
  const double along = along_x ? x : z;
  if (along < std::min(wall.from, wall.to) - 1e-9 || along > std::max(wall.from, wall.to) + 1e-9) return std::nullopt;
  switch (wall.side) {
    case Side::MinX: return x - s.min_x;
    case Side::MaxX: return s.min_x + s.size_x - x;
    case Side::MinZ: return z - s.min_z;
    case Side::MaxZ: return s.min_z + s.size_z - z;
  }
  return std::nullopt;
}

}  // namespace

SnowCover::SnowCover(CoverSpec spec, const CoverSettings& settings) : spec_(std::move(spec)) {
  const std::string name = "\"" + spec_.name + "\": ";
  require(std::isfinite(spec_.min_x) && std::isfinite(spec_.min_z) && std::isfinite(spec_.base_y),
          name + "position must be finite");
  require(std::isfinite(spec_.size_x) && spec_.size_x > 0 && std::isfinite(spec_.size_z) && spec_.size_z > 0,
          name + "size must be finite and > 0");
  require(std::isfinite(spec_.ridge_rise) && spec_.ridge_rise >= 0, name + "ridge rise must be finite and ≥ 0");
  require(std::isfinite(settings.cell_size) && settings.cell_size > 0, name + "cell size must be finite and > 0");
  require(std::isfinite(settings.max_depth) && settings.max_depth > 0, name + "max depth must be finite and > 0");
  require(std::isfinite(settings.edge_max_depth) && settings.edge_max_depth >= 0, name + "edge max depth must be ≥ 0");
  require(std::isfinite(settings.wall_factor) && settings.wall_factor >= 1, name + "wall factor must be ≥ 1");
  require(std::isfinite(spec_.opaque_depth) && spec_.opaque_depth > 0, name + "opaque depth must be > 0");

  const std::uint32_t nx = intervals(spec_.size_x, settings.cell_size, spec_.ridge == Ridge::AlongZ);
  const std::uint32_t nz = intervals(spec_.size_z, settings.cell_size, spec_.ridge == Ridge::AlongX);
  require(static_cast<std::uint64_t>(nx + 1) * (nz + 1) <= kMaxCoverPoints,
          name + "would hold more than " + std::to_string(kMaxCoverPoints) + " points; the cell size is too small");
  columns_ = nx + 1;
  rows_ = nz + 1;
  step_x_ = spec_.size_x / nx;
  step_z_ = spec_.size_z / nz;
  max_depth_ = settings.max_depth;

  const std::size_t n = static_cast<std::size_t>(columns_) * rows_;
  depth_.assign(n, 0.0f);
  limit_.assign(n, max_depth_);
  gain_.assign(n, 1.0f);
  ground_.assign(n, spec_.base_y);
  const float edge_limit = std::min(settings.edge_max_depth, max_depth_);
  const double wall_reach = std::max(step_x_, step_z_) * 1.01;
  for (std::uint32_t r = 0; r < rows_; ++r) {
    for (std::uint32_t c = 0; c < columns_; ++c) {
      const std::size_t i = index(c, r);
      const double x = x_of(c), z = z_of(r);
      if (spec_.ridge == Ridge::AlongX) ground_[i] += spec_.ridge_rise * (1 - std::abs(2.0 * r / nz - 1));
      if (spec_.ridge == Ridge::AlongZ) ground_[i] += spec_.ridge_rise * (1 - std::abs(2.0 * c / nx - 1));
      bool by_wall = false;
      for (const Wall& wall : spec_.walls) {
        const auto d = distance_to(wall, spec_, x, z);
        if (d && *d <= wall_reach) by_wall = true;
      }
      if (by_wall) gain_[i] = settings.wall_factor;
      const bool on_edge = c == 0 || r == 0 || c + 1 == columns_ || r + 1 == rows_;
      if (on_edge && !by_wall) limit_[i] = edge_limit;
    }
  }
  ++live_;
}

SnowCover::~SnowCover() { --live_; }

double SnowCover::cell_area(std::size_t point) const {
  const auto column = static_cast<std::uint32_t>(point % columns_), row = static_cast<std::uint32_t>(point / columns_);
  const double wx = (column == 0 || column + 1 == columns_) ? step_x_ / 2 : step_x_;
  const double wz = (row == 0 || row + 1 == rows_) ? step_z_ / 2 : step_z_;
  return wx * wz;
}

std::optional<std::size_t> SnowCover::nearest(double x, double z) const {
  if (!(x >= spec_.min_x && z >= spec_.min_z && x <= spec_.min_x + spec_.size_x && z <= spec_.min_z + spec_.size_z)) {
    return std::nullopt;
  }
  const double u = (x - spec_.min_x) / step_x_, v = (z - spec_.min_z) / step_z_;
  const auto c = std::min(static_cast<std::uint32_t>(std::lround(u)), columns_ - 1);
  const auto r = std::min(static_cast<std::uint32_t>(std::lround(v)), rows_ - 1);
  return index(c, r);
}

void SnowCover::deposit(std::size_t point, float amount) {
  if (!(amount > 0)) return;  // NaN too; +inf fills the point to its limit
  const float before = depth_[point];
  // min() of a float sum: an amount too small to change a deep cell is lost, never negative.
  depth_[point] = std::min(limit_[point], before + amount * gain_[point]);
  if (depth_[point] != before) ++version_;
}

void SnowCover::fill(float depth) {
  const float d = std::isfinite(depth) ? std::max(0.0f, depth) : 0.0f;
  for (std::size_t i = 0; i < depth_.size(); ++i) depth_[i] = std::min(limit_[i], d);
  ++version_;
}

void SnowCover::set_limit(std::size_t point, float limit) {
  limit_[point] = std::clamp(limit, 0.0f, max_depth_);
  if (depth_[point] > limit_[point]) depth_[point] = limit_[point];
  ++version_;
}

void SnowCover::set_depth(std::size_t point, float depth) {
  const float d = std::clamp(std::isfinite(depth) ? depth : 0.0f, 0.0f, limit_[point]);
  if (d != depth_[point]) {
    depth_[point] = d;
    ++version_;
  }
}

void SnowCover::restore(const CoverState& state) {
  if (state.depth.size() != depth_.size() || state.limit.size() != limit_.size()) {
    throw std::invalid_argument("snow cover \"" + spec_.name + "\": a state of " + std::to_string(state.depth.size()) +
                                " points for a cover of " + std::to_string(depth_.size()));
  }
  depth_ = state.depth;
  limit_ = state.limit;
  ++version_;  // past any version a mesh was built from
}

HeightGrid SnowCover::surface() const {
  HeightGrid g{.columns = columns_, .rows = rows_, .step_x = step_x_, .step_z = step_z_, .origin_x = spec_.min_x,
               .origin_z = spec_.min_z, .heights = {}};
  g.heights.resize(depth_.size());
  for (std::size_t i = 0; i < depth_.size(); ++i) g.heights[i] = ground_[i] + depth_[i];
  return g;
}

std::vector<std::size_t> side_points(const SnowCover& cover, Side side) {
  std::vector<std::size_t> points;
  const bool along_x = side == Side::MinZ || side == Side::MaxZ;
  const std::uint32_t count = along_x ? cover.columns() : cover.rows();
  for (std::uint32_t k = 0; k < count; ++k) {
    switch (side) {
      case Side::MinX: points.push_back(cover.index(0, k)); break;
      case Side::MaxX: points.push_back(cover.index(cover.columns() - 1, k)); break;
      case Side::MinZ: points.push_back(cover.index(k, 0)); break;
      case Side::MaxZ: points.push_back(cover.index(k, cover.rows() - 1)); break;
    }
  }
  return points;
}

}  // namespace aquapool::render::snow
