#include "render/effects/turntable.hpp"

#include <cmath>
#include <vector>

#include "render/error.hpp"
#include "render/json_reader.hpp"
#include "render/objects/mesh_object.hpp"

namespace aquapool::render {

namespace {

class Turntable final : public Effect {
 public:
  Turntable(std::string pool, double degrees_per_tick, std::string path)
      : pool_(std::move(pool)), degrees_per_tick_(degrees_per_tick), path_(std::move(path)) {}

  void connect(const WorldParts& parts) override {
    meshes_ = parts.objects_of_type<MeshObject>();
    if (meshes_.empty()) throw SceneError(path_ + ": turntable needs a mesh object in the scene");
    for (const MeshObject* mesh : meshes_) start_deg_.push_back(mesh->placement().turn_deg);
  }
  void step(const SimulationInput& input) override {
    // fmod keeps the angle exact for large ticks: the turn repeats every 360°.
    const double turned = std::fmod(degrees_per_tick_ * static_cast<double>(input.tick), 360.0);
    for (std::size_t i = 0; i < meshes_.size(); ++i) meshes_[i]->set_turn_deg(start_deg_[i] + turned);
  }
  void apply(FrameState& state) const override { (void)state; }
  std::vector<std::string> data_pools() const override { return {pool_}; }

 private:
  std::string pool_;
  double degrees_per_tick_;
  std::string path_;
  std::vector<MeshObject*> meshes_;
  std::vector<double> start_deg_;
};

}  // namespace

std::unique_ptr<Effect> make_turntable(const EffectSpec& spec, const Scene& scene) {
  (void)scene;
  JsonReader params(spec.params, spec.path);
  std::string pool = params.string("pool", "turn");
  if (pool.empty()) params.fail("pool", "must name a data pool, got \"\"");
  const double degrees_per_tick = params.number("degrees_per_tick", 1.0);
  if (std::abs(degrees_per_tick) > 360) {
    params.fail("degrees_per_tick", "must be within ±360, got " + std::to_string(degrees_per_tick));
  }
  params.finish({"type"});
  return std::make_unique<Turntable>(std::move(pool), degrees_per_tick, spec.path);
}

}  // namespace aquapool::render
