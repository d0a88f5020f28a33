#pragma once
// A scene object with its own geometry (a street, a bump-mapped plane, a mesh), drawn
// by the renderer for every channel. Effects change it between frames through
// Effect::connect (which hands them the World's objects) and Effect::step.

#include <cstdint>
#include <string>

#include "render/camera.hpp"

namespace aquapool::render {

// What a draw call may use. When draw() runs, GL_PROJECTION and GL_MODELVIEW hold the
// channel's camera (world coordinates), the viewport is the channel's, and the depth
// buffer is cleared for the frame. Whatever GL state the callee changes is restored
// after it returns (glPushAttrib / glPopAttrib around every call).
struct DrawContext {
  const Camera& camera;
  std::uint32_t viewport_width = 0;
  std::uint32_t viewport_height = 0;
  std::uint64_t tick = 0;  // the frame's simulation tick (SimulationInput::tick)
};

class SceneObject {
 public:
  explicit SceneObject(std::string id) : id_(std::move(id)) {}
  virtual ~SceneObject() = default;
  SceneObject(const SceneObject&) = delete;
  SceneObject& operator=(const SceneObject&) = delete;

  const std::string& id() const { return id_; }
  virtual void draw(const DrawContext& context) const = 0;

 private:
  std::string id_;
};

}  // namespace aquapool::render
