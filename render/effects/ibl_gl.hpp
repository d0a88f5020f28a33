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
