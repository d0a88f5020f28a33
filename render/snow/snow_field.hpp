#pragma once
// The covers of a scene and the rule that joins two of them at a kerb (§4 of the snow
// paper): the road's snow along the kerb may rise only to the pavement's level; where it
// gets there, the maximum is lifted on both sides and the two blankets are held at one
// height, so the snow runs smoothly over the kerb with no crack between them.
// Thread safety: none.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "render/snow/cover.hpp"

namespace aquapool::render::snow {

// Cover `low` (the road) meets cover `high` (the pavement) along a kerb: side
// `low_side` of the one is side `high_side` of the other, with as many points along it.
struct KerbSpec {
  std::size_t low = 0, high = 0;
  Side low_side = Side::MaxZ, high_side = Side::MinZ;
};

class SnowField {
 public:
  // Throws std::invalid_argument for a kerb naming a cover out of range, the same cover
  // twice, or sides with different point counts or that do not lie on one line.
  SnowField(std::vector<std::unique_ptr<SnowCover>> covers, std::vector<KerbSpec> kerbs);

  // Where a flake at (x, y, z) lands: the cover under it and its nearest point, if the
  // flake is at or below the snow's top there. Covers are checked in order.
  struct Landing {
    std::size_t cover = 0, point = 0;
  };
  std::optional<Landing> landing(double x, double y, double z) const;
  // Whether any cover lies under (x, z).
  bool over_a_cover(double x, double z) const;

  void deposit(const Landing& at, float amount);
  // Applies the kerb rule; call after each tick's deposits.
  void settle();
  void fill(float depth);

  std::size_t cover_count() const { return covers_.size(); }
  const SnowCover& cover(std::size_t i) const { return *covers_[i]; }
  // Whether point k along kerb `kerb` has joined (its maximum lifted).
  bool joined(std::size_t kerb, std::size_t k) const { return kerbs_[kerb].joined[k]; }
  std::size_t kerb_count() const { return kerbs_.size(); }
  std::size_t kerb_length(std::size_t kerb) const { return kerbs_[kerb].low_points.size(); }
  // The points of kerb `kerb` on its low and high cover, in order along the kerb.
  std::size_t kerb_low_point(std::size_t kerb, std::size_t k) const { return kerbs_[kerb].low_points[k]; }
  std::size_t kerb_high_point(std::size_t kerb, std::size_t k) const { return kerbs_[kerb].high_points[k]; }

  // For a checkpoint (snow_state.hpp): putting covers and kerb joins back. Throws
  // std::invalid_argument for another count of covers, points, kerbs or kerb points,
  // before changing anything.
  void restore(const std::vector<CoverState>& covers, const std::vector<std::vector<bool>>& joins);

 private:
  struct Kerb {
    KerbSpec spec;
    std::vector<std::size_t> low_points, high_points;
    std::vector<bool> joined;
  };
  std::vector<std::unique_ptr<SnowCover>> covers_;
  std::vector<Kerb> kerbs_;
};

}  // namespace aquapool::render::snow
