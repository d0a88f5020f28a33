#pragma once
// An effect animates part of a scene from the shared inputs of one frame. Effects are
// deterministic functions of (scene, their parameters, the inputs): every render node
// steps its own copy from the same tick and pool values and so shows the same picture.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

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
};

}  // namespace aquapool::render
