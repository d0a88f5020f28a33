#pragma once
// The trail (droplet paper, §3.3.1): the texels a droplet passed shine more. Each texel
// keeps the last tick a droplet covered it; its wetness is a function of its age alone
// (1 when just wetted, falling linearly to 0 after dry_ticks), so the map a node holds
// at tick T does not depend on which ticks it simulated on the way. GL-free.

#include <cstdint>
#include <vector>

#include "render/droplet/droplet_physics.hpp"

namespace aquapool::render::droplet {

class WetMap {
 public:
  // Throws SceneError for a zero size or dry_ticks.
  WetMap(std::uint32_t width, std::uint32_t height, std::uint32_t dry_ticks);

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  std::uint32_t dry_ticks() const { return dry_ticks_; }

  // Marks the texels within radius_m of the droplet (plane coordinates st) as wet at
  // `tick`. Ticks only grow: a mark never moves a texel's last tick back.
  void mark(Eigen::Vector2d st, double radius_m, Eigen::Vector2d plane_size_m, std::uint64_t tick);
  // Every texel's wetness at `tick` as 0…255, row 0 at the bottom (a GL texture).
  void wetness(std::uint64_t tick, std::vector<std::uint8_t>& out) const;
  void clear();

 private:
  std::uint32_t width_, height_, dry_ticks_;
  std::vector<std::uint64_t> wet_since_;  // last wet tick + 1; 0 = never wet
};

}  // namespace aquapool::render::droplet
