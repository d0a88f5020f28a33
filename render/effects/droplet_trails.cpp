#include "render/effects/droplet_trails.hpp"

#include "render/effects/droplet_flow.hpp"
#include "render/error.hpp"
#include "render/json_reader.hpp"

namespace aquapool::render {

namespace {

class DropletTrails final : public Effect {
 public:
  DropletTrails(std::string path, std::uint32_t dry_ticks) : path_(std::move(path)), dry_ticks_(dry_ticks) {}

  void connect(const WorldParts& parts) override {
    const auto flows = parts.effects_of_type<DropletFlow>();
    if (flows.empty()) throw SceneError(path_ + ": droplet_trails needs a droplet_flow effect in the scene");
    flows.front()->enable_trails(dry_ticks_);
  }
  // The flow marks the wet map as it steps, and the surface draws it: nothing to do here.
  void step(const SimulationInput&) override {}
  void apply(FrameState&) const override {}

 private:
  std::string path_;
  std::uint32_t dry_ticks_;
};

}  // namespace

std::unique_ptr<Effect> make_droplet_trails(const EffectSpec& spec, const Scene&) {
  JsonReader params(spec.params, spec.path);
  const std::uint32_t dry_ticks = params.integer("dry_ticks", 1, 1'000'000, 600);
  params.finish({"type"});
  return std::make_unique<DropletTrails>(spec.path, dry_ticks);
}

}  // namespace aquapool::render
