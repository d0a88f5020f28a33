#include "render/effects/fan_rotation.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "render/error.hpp"
#include "render/json_reader.hpp"

namespace aquapool::render {

namespace {

class FanRotation final : public Effect {
 public:
  FanRotation(std::string pool, const Scene& scene) : pool_(std::move(pool)), angles_(scene.fans.size(), 0.0) {
    elements_.reserve(scene.fans.size());
    for (const Fan& fan : scene.fans) elements_.push_back(fan.data_element);
  }

  void step(const SimulationInput& input) override {
    const auto pool = input.data.find(pool_);
    if (pool == input.data.end()) return;
    const DataElements& elements = pool->second;
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      if (elements_[i] >= elements.size() || elements[elements_[i]].empty()) continue;
      const float angle = elements[elements_[i]][0];
      if (std::isfinite(angle)) angles_[i] = static_cast<double>(angle);
    }
  }

  void apply(FrameState& state) const override { state.fan_angle_deg = angles_; }
  std::vector<std::string> data_pools() const override { return {pool_}; }

 private:
  std::string pool_;
  std::vector<std::uint32_t> elements_;
  std::vector<double> angles_;
};

}  // namespace

std::unique_ptr<Effect> make_fan_rotation(const EffectSpec& spec, const Scene& scene) {
  JsonReader params(spec.params, spec.path);
  std::string pool = params.string("pool", "fan");
  if (pool.empty()) params.fail("pool", "must name a data pool, got \"\"");
  params.finish({"type"});
  return std::make_unique<FanRotation>(std::move(pool), scene);
}

}  // namespace aquapool::render
