#pragma once
// The GL side of image_based_lighting: the irradiance map and the panorama as float
// textures, the per-pixel shader and the panorama background. GL objects are made on
// first use in the context current then (a World draws in one context) and live as
// long as that context. GLSL 1.20 (the OSMesa compatibility context has it).

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "render/ibl/panorama.hpp"
#include "render/objects/mesh_object.hpp"

namespace aquapool::render {

inline constexpr std::size_t kCachedBackgroundViews = 4;

struct IblLook {
  ibl::Panorama irradiance;
  std::optional<ibl::Panorama> background;  // none: the scene's clear colour stays
  double exposure_scale = 1.0;
};

// Per vertex, as the paper: each frame, each vertex's world normal looks up the map on
// the CPU, and the tone-mapped colour is interpolated across the triangle.
std::shared_ptr<const MeshShading> make_per_vertex_shading(std::shared_ptr<const IblLook> look);
// Per pixel, the paper's future work: a fragment shader looks the map up per pixel.
std::shared_ptr<const MeshShading> make_per_pixel_shading(std::shared_ptr<const IblLook> look);

// Draws look.background behind everything drawn so far (at the far plane, depth-tested),
// for the camera loaded on GL_PROJECTION and GL_MODELVIEW.
//
// The background depends only on the view and the exposure, and its shader (an acos
// and an atan per pixel, then the tone map) costs about 10 ms a frame at 800×600 on
// llvmpipe. So each view (camera and viewport) is shaded once into a texture of the
// viewport's size, and every frame copies that texture, texel for pixel, at the far
// plane. Every frame goes through the texture, the first of a view too: the texture and
// the frame buffer round the shader's output differently in about one pixel in 10,000,
// and a frame must not depend on whether its view was new. A view that changes every
// frame (a tracked head) costs the shading plus the copy. The last
// kCachedBackgroundViews views are kept (stereo, several channels of a pipe).
class PanoramaBackground {
 public:
  explicit PanoramaBackground(std::shared_ptr<const IblLook> look);
  ~PanoramaBackground();
  void draw() const;

 private:
  struct Gl;
  std::shared_ptr<const IblLook> look_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace aquapool::render
