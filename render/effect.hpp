#pragma once
// An effect animates part of a scene from the shared inputs of one frame. Effects are
// deterministic functions of (scene, their parameters, the inputs): every render node
// steps its own copy from the same tick and pool values and so shows the same picture.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/scene_object.hpp"

namespace aquapool::render {

// Each element of a data pool as its floats.
using DataElements = std::vector<std::vector<float>>;

// What one frame is drawn from: the simulation tick and the data pools' values.
struct SimulationInput {
  std::uint64_t tick = 0;
  std::map<std::string, DataElements, std::less<>> data;
};

// The animated state of a scene's objects for one frame, indexed like Scene::fans.
struct FrameState {
  std::vector<double> fan_angle_deg;
};

class Effect;

// The parts of a World, for Effect::connect: an effect finds the objects it animates
// (snow falls on a street's covers) and the effects it works with (trails follow the
// droplets) by their type.
struct WorldParts {
  std::span<const std::unique_ptr<SceneObject>> objects;
  std::span<const std::unique_ptr<Effect>> effects;

  // Every object or effect of type T, in scene order.
  template <class T>
  std::vector<T*> objects_of_type() const {
    return of_type<T>(objects);
  }
  template <class T>
  std::vector<T*> effects_of_type() const {
    return of_type<T>(effects);
  }

 private:
  template <class T, class Base>
  static std::vector<T*> of_type(std::span<const std::unique_ptr<Base>> parts) {
    std::vector<T*> found;
    for (const auto& part : parts) {
      if (auto* p = dynamic_cast<T*>(part.get())) found.push_back(p);
    }
    return found;
  }
};

class Effect {
 public:
  virtual ~Effect() = default;
  Effect() = default;
  Effect(const Effect&) = delete;
  Effect& operator=(const Effect&) = delete;

  // Advances the effect to this frame's input.
  virtual void step(const SimulationInput& input) = 0;
  // Writes what the effect controls into the frame's state.
  virtual void apply(FrameState& state) const = 0;
  // The data pools this effect reads from SimulationInput::data: a render node
  // subscribes to exactly these.
  virtual std::vector<std::string> data_pools() const { return {}; }
  // Called once, after the World has built every object and effect of the scene.
  // Throws SceneError if the scene lacks what the effect needs.
  virtual void connect(const WorldParts& parts) { (void)parts; }
  // Draws what the effect shows itself (particles, a cover), after the scene's objects,
  // under the contract of DrawContext.
  virtual void draw(const DrawContext& context) const { (void)context; }

  // Checkpoints (render/checkpoint.hpp). An effect whose state depends on every tick
  // before this one (the snow's covers) returns its seed here and saves and restores
  // that state, so a node that starts late replays only from a checkpoint's tick.
  // Effects that are a function of this frame's input alone, or that keep a bounded
  // window of recent ticks (the droplets), keep these defaults and are not saved.
  virtual std::optional<std::uint64_t> checkpoint_seed() const { return std::nullopt; }
  virtual std::vector<std::byte> save_state() const { return {}; }
  // Throws CheckpointError with a field under `path` and then changes nothing.
  virtual void restore_state(std::span<const std::byte> state, const std::string& path) {
    (void)state;
    (void)path;
  }
};

}  // namespace aquapool::render
