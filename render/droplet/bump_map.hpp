#pragma once
// The micro-structure of a bump-mapped plane (droplet paper, §3): a height map derived
// from the surface's texture (its luminance: dark cracks low, bright stones high),
// and bump normals from it by central finite differences. GL-free, so the droplet
// simulation and its benchmark run without a context.
//
// Coordinates: (s, t) in [0, 1]², s left to right, t bottom to top of the plane. Row 0
// of the map is the bottom row (t = 0), as in a GL texture. Normals are in the plane's
// own frame: x along the plane's right, y along its up (towards the top edge), z along
// its normal N'. Outside the map, sampling clamps to the border texels.
//
// The core takes luminance, not an image: reading and decoding a texture is the
// renderer's business (render/image.hpp's `luminance_bottom_up`), so this folder needs
// nothing but Eigen.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace aquapool::render::droplet {

// A texture's brightness in [0, 1], row 0 at the bottom (t = 0), width × height values.
struct Luminance {
  std::uint32_t width = 0, height = 0;
  std::vector<float> values;
};

class BumpMap {
 public:
  // Heights h in metres, row 0 at the bottom, width × height texels covering a plane
  // of size_m (width, height in metres). Throws SceneError for an empty map, a size
  // that is not finite and positive, or a height count that does not match.
  BumpMap(std::uint32_t width, std::uint32_t height, std::vector<float> heights_m, Eigen::Vector2d size_m);

  // `luminance` resampled to `resolution` texels across (rows in proportion, at least 2
  // each way: area average when shrinking, bilinear when growing), times
  // bump_height_m. Throws SceneError for an empty or inconsistent luminance.
  static BumpMap from_luminance(const Luminance& luminance, std::uint32_t resolution, double bump_height_m,
                                Eigen::Vector2d size_m);

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  Eigen::Vector2d size_m() const { return size_m_; }
  float height_at(std::uint32_t x, std::uint32_t y) const { return heights_[index(x, y)]; }
  // The unit bump normal of texel (x, y), plane frame.
  const Eigen::Vector3f& normal_at(std::uint32_t x, std::uint32_t y) const { return normals_[index(x, y)]; }
  // The bilinearly interpolated normal at (s, t), renormalised; clamps outside [0, 1]².
  Eigen::Vector3d normal(double s, double t) const;
  // The normalised mean of the normals at k × k points spread over a disc of
  // radius_m around (s, t) (the points of the grid that fall inside it; k = 1 is the
  // centre alone, the paper's choice). The paper notes that averaging weakens the
  // bumps' pull; aquapool-bench droplet measures by how much.
  Eigen::Vector3d footprint_normal(double s, double t, double radius_m, std::uint32_t k) const;

 private:
  std::size_t index(std::uint32_t x, std::uint32_t y) const { return std::size_t{y} * width_ + x; }

  std::uint32_t width_ = 0, height_ = 0;
  std::vector<float> heights_;
  std::vector<Eigen::Vector3f> normals_;
  Eigen::Vector2d size_m_;
};

}  // namespace aquapool::render::droplet
