#include "render/world.hpp"

#include <GL/gl.h>

#include <algorithm>

namespace aquapool::render {

namespace {

FrameState initial_state(const Scene& scene) {
  FrameState state;
  state.fan_angle_deg.assign(scene.fans.size(), 0.0);
  return state;
}

// Runs `draw` with the GL state and matrices it may change saved and restored, so that
// no object or effect leaks state into the next.
template <class Draw>
void isolated(Draw&& draw) {
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  draw();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glPopAttrib();
}

}  // namespace

World::World(Scene scene, const EffectRegistry& registry, const ObjectRegistry& objects)
    : scene_(std::move(scene)), state_(initial_state(scene_)) {
  objects_.reserve(scene_.objects.size());
  for (const ObjectSpec& spec : scene_.objects) objects_.push_back(objects.create(spec, scene_));
  effects_.reserve(scene_.effects.size());
  for (const EffectSpec& spec : scene_.effects) effects_.push_back(registry.create(spec, scene_));
  const WorldParts parts{.objects = objects_, .effects = effects_};
  for (const auto& effect : effects_) effect->connect(parts);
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
  tick_ = input.tick;
  for (const auto& effect : effects_) effect->step(input);
  state_ = initial_state(scene_);
  for (const auto& effect : effects_) effect->apply(state_);
}

void World::draw(const DrawContext& context) const {
  for (const auto& object : objects_) isolated([&] { object->draw(context); });
  for (const auto& effect : effects_) isolated([&] { effect->draw(context); });
}

}  // namespace aquapool::render
