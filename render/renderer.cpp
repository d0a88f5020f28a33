#include "render/renderer.hpp"

#include <GL/gl.h>

#include <string>

#include "render/camera.hpp"
#include "render/error.hpp"
#include "render/objects/fan.hpp"

namespace aquapool::render {

namespace {

std::string channel_name(std::size_t i) { return "render_frame: channel " + std::to_string(i); }

void validate(const Scene& scene, const FrameState& state, const pools::PipeElement& pipe,
              std::span<const pools::ProjectorElement> projectors) {
  if (state.fan_angle_deg.size() != scene.fans.size()) {
    throw RenderError("render_frame: frame state has " + std::to_string(state.fan_angle_deg.size()) +
                      " fan angles for a scene of " + std::to_string(scene.fans.size()) + " fans");
  }
  if (pipe.channel_count == 0 || pipe.channel_count > pools::kMaxChannels) {
    throw RenderError("render_frame: pipe channel_count must be in [1, " + std::to_string(pools::kMaxChannels) +
                      "], got " + std::to_string(pipe.channel_count));
  }
  for (std::size_t i = 0; i < pipe.channel_count; ++i) {
    const pools::Channel& c = pipe.channels[i];
    if (c.width == 0 || c.height == 0 || std::uint64_t{c.x} + c.width > pipe.width ||
        std::uint64_t{c.y} + c.height > pipe.height) {
      throw RenderError(channel_name(i) + ": viewport " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                        " at (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ") is empty or outside the " +
                        std::to_string(pipe.width) + "x" + std::to_string(pipe.height) + " display");
    }
    if (c.projector >= projectors.size()) {
      throw RenderError(channel_name(i) + ": projector " + std::to_string(c.projector) + " out of range (" +
                        std::to_string(projectors.size()) + " projector elements)");
    }
  }
}

void set_fixed_function_state() {
  // Nothing that could make two nodes' frames differ for the same inputs: flat colours,
  // no blending, no dithering, no lighting.
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  glDisable(GL_SCISSOR_TEST);
  glShadeModel(GL_FLAT);
}

}  // namespace

Image render_frame(OffscreenContext& context, const World& world, const pools::PipeElement& pipe,
                   std::span<const pools::ProjectorElement> projectors) {
  const Scene& scene = world.scene();
  const FrameState& state = world.state();
  validate(scene, state, pipe, projectors);
  if (context.width() != pipe.width || context.height() != pipe.height) {
    context.resize(pipe.width, pipe.height);
  } else {
    context.make_current();
  }
  set_fixed_function_state();
  const Color& bg = scene.background;
  glViewport(0, 0, static_cast<GLsizei>(pipe.width), static_cast<GLsizei>(pipe.height));
  glClearColor(bg[0], bg[1], bg[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  for (std::size_t i = 0; i < pipe.channel_count; ++i) {
    const pools::Channel& c = pipe.channels[i];
    Camera camera;
    try {
      camera = make_camera(projectors[c.projector], c.eye);
    } catch (const CameraError& e) {
      throw CameraError(channel_name(i) + " (projector " + std::to_string(c.projector) + "): " + e.what());
    }
    // GL counts viewport rows from the bottom; channels count them from the top.
    glViewport(static_cast<GLint>(c.x), static_cast<GLint>(pipe.height - c.y - c.height),
               static_cast<GLsizei>(c.width), static_cast<GLsizei>(c.height));
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(camera.projection.data());
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(camera.view.data());
    for (std::size_t f = 0; f < scene.fans.size(); ++f) draw_fan(scene.fans[f], state.fan_angle_deg[f], bg);
    world.draw({.camera = camera, .viewport_width = c.width, .viewport_height = c.height, .tick = world.tick()});
  }

  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    throw RenderError("render_frame: glGetError " + std::to_string(error));
  }
  return context.read_pixels();
}

}  // namespace aquapool::render
