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

Checkpoint World::checkpoint_identity() const {
  Checkpoint c{.scene = scene_.name, .parameters = scene_parameters(scene_), .tick = tick_, .sections = {}};
  for (std::size_t i = 0; i < effects_.size(); ++i) {
    if (const auto seed = effects_[i]->checkpoint_seed()) {
      c.sections.push_back({.path = scene_.effects[i].path, .type = scene_.effects[i].type, .seed = *seed, .state = {}});
    }
  }
  return c;
}

bool World::has_checkpoint_state() const {
  return std::any_of(effects_.begin(), effects_.end(), [](const auto& e) { return e->checkpoint_seed().has_value(); });
}

std::vector<std::byte> World::save_checkpoint() const {
  Checkpoint c = checkpoint_identity();
  std::size_t section = 0;
  for (const auto& effect : effects_) {
    if (effect->checkpoint_seed()) c.sections[section++].state = effect->save_state();
  }
  return encode_checkpoint(c);
}

std::uint64_t World::restore_checkpoint(std::span<const std::byte> bytes) {
  return restore_checkpoint(decode_checkpoint(bytes));
}

std::uint64_t World::restore_checkpoint(const Checkpoint& found) {
  check_same_simulation(found, checkpoint_identity());
  // One stateful effect is all a scene has today (snowfall): with two, a second that
  // refused its state would leave the first restored. Decoding checks everything
  // first, so what is left to fail here is a state the decoder let through.
  std::size_t section = 0;
  for (const auto& effect : effects_) {
    if (!effect->checkpoint_seed()) continue;
    const CheckpointSection& s = found.sections[section++];
    effect->restore_state(s.state, s.path);
  }
  tick_ = found.tick;
  return found.tick;
}

void World::draw(const DrawContext& context) const {
  for (const auto& object : objects_) isolated([&] { object->draw(context); });
  for (const auto& effect : effects_) isolated([&] { effect->draw(context); });
}

}  // namespace aquapool::render
