#pragma once
// bump_surface: the droplet scene's tilted, textured plane (droplet paper, §3). Its
// height map is the texture's luminance (render/droplet/bump_map.hpp); it is drawn as
// one quad with per-fragment bump-mapped lighting in GLSL 1.20 (diffuse + Blinn–Phong
// specular from the same bump normals that steer the droplets). Where a droplet_trails
// effect shows a wet map, wet texels are darker and glossier; without one the surface
// has no gloss texture at all.
//
// GL resources are made on the first draw and belong to the context current then; a
// draw in another context (glIsProgram false) makes them anew there.

#include <memory>
#include <string_view>

#include "render/droplet/bump_map.hpp"
#include "render/droplet/droplet_physics.hpp"
#include "render/droplet/wet_map.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"
#include "render/scene_object.hpp"

namespace aquapool::render {

inline constexpr std::string_view kBumpSurfaceType = "bump_surface";

// The texture's Rec. 709 luma (the brightness a person sees, so bright stones are
// high), bottom row first: what droplet::BumpMap::from_luminance takes.
droplet::Luminance texture_luminance(const Image& texture);

struct SurfaceLook {
  Eigen::Vector3d light_direction{-0.35, 0.75, 0.55};  // world, towards the light
  double ambient = 0.3, diffuse = 0.8;
  double shininess = 48;
  double base_gloss = 0.06;  // specular strength of dry texels
  double wet_gloss = 0.8;    // added at full wetness
};

class BumpSurface final : public SceneObject {
 public:
  BumpSurface(std::string id, Image texture, std::shared_ptr<const droplet::BumpMap> bumps, droplet::PlaneFrame plane,
              SurfaceLook look);
  ~BumpSurface() override;

  const droplet::PlaneFrame& plane() const { return plane_; }
  const std::shared_ptr<const droplet::BumpMap>& bumps() const { return bumps_; }
  const SurfaceLook& look() const { return look_; }
  // The texture as read (top row first), for rebuilding the bump map at another
  // resolution (aquapool-bench droplet).
  const Image& texture() const { return texture_; }

  // From now on draw() shows `wet`'s wetness at the frame's tick (droplet_trails).
  void show_wetness(const droplet::WetMap* wet) { wet_ = wet; }
  // Whether a gloss texture exists, on the CPU or in GL: only once a wet map is shown.
  bool has_gloss_map() const { return wet_ != nullptr; }

  void draw(const DrawContext& context) const override;

 private:
  struct GlState;

  Image texture_;
  std::shared_ptr<const droplet::BumpMap> bumps_;
  droplet::PlaneFrame plane_;
  SurfaceLook look_;
  const droplet::WetMap* wet_ = nullptr;
  std::unique_ptr<GlState> gl_;
};

// Scene keys (docs/DROPLET.md): texture, width, height, center, tilt_deg, bump_height,
// resolution, light_direction, ambient, diffuse, shininess, base_gloss, wet_gloss.
std::unique_ptr<SceneObject> make_bump_surface(const ObjectSpec& spec, const Scene& scene);

}  // namespace aquapool::render
