#include "render/world.hpp"

#include <algorithm>

namespace aquapool::render {

namespace {

FrameState initial_state(const Scene& scene) {
  FrameState state;
  state.fan_angle_deg.assign(scene.fans.size(), 0.0);
  return state;
}

}  // namespace

World::World(Scene scene, const EffectRegistry& registry) : scene_(std::move(scene)), state_(initial_state(scene_)) {
  effects_.reserve(scene_.effects.size());
  for (const EffectSpec& spec : scene_.effects) effects_.push_back(registry.create(spec, scene_));
}

std::vector<std::string> World::data_pools() const {
  std::vector<std::string> pools;
  for (const auto& effect : effects_) {
    for (auto& name : effect->data_pools()) {
      if (std::find(pools.begin(), pools.end(), name) == pools.end()) pools.push_back(std::move(name));
    }
  }
  return pools;
}

void World::step(const SimulationInput& input) {
  for (const auto& effect : effects_) effect->step(input);
  state_ = initial_state(scene_);
  for (const auto& effect : effects_) effect->apply(state_);
}

}  // namespace aquapool::render
