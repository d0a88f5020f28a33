#pragma once
// A scene with its effects, ready to step frame by frame. Only the effects the scene
// declares are constructed and stepped.
// Thread safety: none; one World per render thread.

#include <memory>
#include <string>
#include <vector>

#include "render/effect.hpp"
#include "render/effect_registry.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

class World {
 public:
  // Constructs each effect of scene.effects from `registry`, in file order. Throws
  // SceneError for an unknown type or a bad parameter. The registry is used only here.
  explicit World(Scene scene, const EffectRegistry& registry = builtin_effects());

  // Steps every effect with this frame's input, then rebuilds state() from them.
  void step(const SimulationInput& input);

  const Scene& scene() const { return scene_; }
  // The data pools the scene's effects read, each once, in the order first named.
  std::vector<std::string> data_pools() const;
  const FrameState& state() const { return state_; }
  std::size_t effect_count() const { return effects_.size(); }

 private:
  Scene scene_;
  std::vector<std::unique_ptr<Effect>> effects_;
  FrameState state_;
};

}  // namespace aquapool::render
