#pragma once
// A scene with its objects and effects, ready to step frame by frame. Only the objects
// and effects the scene declares are constructed, stepped and drawn.
// Thread safety: none; one World per render thread.

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "render/checkpoint.hpp"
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

  // Checkpoints (render/checkpoint.hpp): whether any effect keeps state across ticks,
  // that state at tick() as bytes, and loading such bytes. restore_checkpoint() throws
  // CheckpointError — another scene, seed, parameters or format, a corrupt or cut
  // checkpoint — and then changes nothing; after it tick() is the checkpoint's and
  // stepping goes on from there. Returns that tick. A caller that decoded the bytes
  // already (to look at the tick first) passes what decode_checkpoint() gave.
  bool has_checkpoint_state() const;
  std::vector<std::byte> save_checkpoint() const;
  std::uint64_t restore_checkpoint(std::span<const std::byte> bytes);
  std::uint64_t restore_checkpoint(const Checkpoint& found);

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

  // This world's checkpoint without states: what a loaded one must match.
  Checkpoint checkpoint_identity() const;
};

}  // namespace aquapool::render
