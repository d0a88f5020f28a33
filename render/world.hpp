#pragma once
// A scene with its objects and effects, ready to step frame by frame. Only the objects
// and effects the scene declares are constructed, stepped and drawn.
// Thread safety: none; one World per render thread.

#include <memory>
#include <string>
#include <vector>

#include "render/effect.hpp"
#include "render/effect_registry.hpp"
#include "render/object_registry.hpp"
#include "render/scene.hpp"
#include "render/scene_object.hpp"

namespace aquapool::render {

class World {
 public:
  // Constructs each object of scene.objects and each effect of scene.effects from the
  // registries, in file order, then connects every effect to the parts. Throws
  // SceneError for an unknown type, a bad parameter or a missing part. The registries
  // are used only here.
  explicit World(Scene scene, const EffectRegistry& registry = builtin_effects(),
                 const ObjectRegistry& objects = builtin_objects());

  // Steps every effect with this frame's input, then rebuilds state() from them.
  void step(const SimulationInput& input);

  // Draws the objects, then what the effects draw themselves, for one channel (the
  // renderer has loaded its camera). Each call runs between glPushAttrib(GL_ALL_ATTRIB_BITS)
  // and glPopAttrib, with the matrices saved too.
  void draw(const DrawContext& context) const;

  const Scene& scene() const { return scene_; }
  // The data pools the scene's effects read, each once, in the order first named.
  std::vector<std::string> data_pools() const;
  const FrameState& state() const { return state_; }
  std::uint64_t tick() const { return tick_; }
  std::size_t effect_count() const { return effects_.size(); }
  std::size_t object_count() const { return objects_.size(); }

 private:
  Scene scene_;
  std::vector<std::unique_ptr<SceneObject>> objects_;
  std::vector<std::unique_ptr<Effect>> effects_;
  FrameState state_;
  std::uint64_t tick_ = 0;
};

}  // namespace aquapool::render
