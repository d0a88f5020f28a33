#pragma once
// One snow cover (§3 of the snow paper): a height matrix of snow depth over a
// rectangle of the scene — a road, a pavement, a roof — with the rules that shape it:
// a maximum depth at the edges so that corners stay soft (§3.4), thicker snow by a
// wall (§4), and a hard maximum everywhere so that no count of flakes takes a cell
// past a bound. Depths are floats: see docs/SNOW.md for what a cell hit a million
// times holds.
// Thread safety: none.

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/snow/grid.hpp"

namespace aquapool::render::snow {

// Which way a roof's ridge runs; the roof slopes down on both sides of it.
enum class Ridge { None, AlongX, AlongZ };

enum class Side { MinX, MaxX, MinZ, MaxZ };

// A stretch of a cover's side that stands against a wall, from `from` to `to` along
// the side (x for MinZ/MaxZ, z for MinX/MaxX).
struct Wall {
  Side side = Side::MaxZ;
  double from = 0, to = 0;
};

// Where a cover lies, as the object carrying it (render/objects/street.hpp) exposes it.
struct CoverSpec {
  std::string name;
  double min_x = 0, min_z = 0, size_x = 1, size_z = 1;
  double base_y = 0;      // the ground under the snow; a roof's eaves
  Ridge ridge = Ridge::None;
  double ridge_rise = 0;  // ridge height above base_y
  float opaque_depth = 0.05f;  // snow this deep or deeper is drawn opaque (§3.3), per material
  std::vector<Wall> walls;
};

struct CoverSettings {
  double cell_size = 0.25;      // requested spacing of matrix points, m
  float max_depth = 2.0f;       // no point ever holds more
  float edge_max_depth = 0.06f; // points on an edge that is not against a wall (§3.4)
  float wall_factor = 1.5f;     // deposits within one cell of a wall count this many times
};

// The largest matrix a cover may hold, so that a tiny cell size is a clear error, not
// an exhausted memory.
inline constexpr std::size_t kMaxCoverPoints = 4'000'000;

// The part of a cover that snowfall changes, for a checkpoint (render/snow/snow_state.hpp):
// every point's depth and limit (the kerb rule lifts limits), in index order.
struct CoverState {
  std::vector<float> depth, limit;
};

class SnowCover {
 public:
  // Throws std::invalid_argument naming the value for a non-finite or non-positive
  // size or cell, a negative rise, or more than kMaxCoverPoints points. A ridge roof
  // gets an even number of intervals across its slopes, so the ridge is a row of points.
  SnowCover(CoverSpec spec, const CoverSettings& settings);
  ~SnowCover();
  SnowCover(const SnowCover&) = delete;
  SnowCover& operator=(const SnowCover&) = delete;

  const CoverSpec& spec() const { return spec_; }
  std::uint32_t columns() const { return columns_; }
  std::uint32_t rows() const { return rows_; }
  double step_x() const { return step_x_; }
  double step_z() const { return step_z_; }
  std::size_t index(std::uint32_t column, std::uint32_t row) const {
    return static_cast<std::size_t>(row) * columns_ + column;
  }

  float depth(std::size_t point) const { return depth_[point]; }
  float limit(std::size_t point) const { return limit_[point]; }
  double ground(std::size_t point) const { return ground_[point]; }
  double top(std::size_t point) const { return ground_[point] + depth_[point]; }
  double x_of(std::uint32_t column) const { return spec_.min_x + step_x_ * column; }
  double z_of(std::uint32_t row) const { return spec_.min_z + step_z_ * row; }

  // The area whose flakes land on `point`, m²: a cell, half of one on an edge, a
  // quarter in a corner. A flake's snow is spread over it, so edges are not starved.
  double cell_area(std::size_t point) const;

  // The point nearest (x, z), or nothing if (x, z) lies outside the rectangle.
  std::optional<std::size_t> nearest(double x, double z) const;

  // Adds a flake's `amount` (m) at `point`, scaled by the wall factor there and capped
  // by the point's limit. NaN, zero and negative amounts add nothing.
  void deposit(std::size_t point, float amount);
  // Sets every point to `depth` (the preset depth of a scene without snowfall), capped
  // by each point's limit.
  void fill(float depth);
  // For the rules joining covers (snow_field.hpp): a new limit (≤ max_depth) and a new
  // depth (capped by the limit) at one point.
  void set_limit(std::size_t point, float limit);
  void set_depth(std::size_t point, float depth);
  float max_depth() const { return max_depth_; }
  // For a checkpoint (snow_state.hpp): putting a state back exactly, with no clamping
  // (snow_state.cpp checked the values against this cover). Throws
  // std::invalid_argument for another point count.
  void restore(const CoverState& state);

  // The snow's top surface, for triangulation and normals.
  HeightGrid surface() const;
  // Bumped by every change, so a mesh is rebuilt only when the snow moved.
  std::uint64_t version() const { return version_; }

  // How many covers exist in this process: lets a test prove that a scene without snow
  // builds none.
  static int live_count() { return live_.load(); }

 private:
  CoverSpec spec_;
  std::uint32_t columns_ = 0, rows_ = 0;
  double step_x_ = 0, step_z_ = 0;
  float max_depth_ = 0;
  std::vector<float> depth_, limit_, gain_;
  std::vector<double> ground_;
  std::uint64_t version_ = 0;
  static inline std::atomic<int> live_{0};
};

// Point indices along `side` of `cover`, in increasing x or z.
std::vector<std::size_t> side_points(const SnowCover& cover, Side side);

}  // namespace aquapool::render::snow
