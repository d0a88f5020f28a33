#pragma once
// droplet_flow: water droplets meandering down a bump_surface (droplet paper, §3),
// drawn as lit, shiny spheres (point-sprite impostors shaded in GLSL 1.20). The simulation (render/droplet/droplet_simulation.hpp)
// is a function of (scene, seed, tick); the tick is the version of data pool "pool"
// (default "droplet"), which aquapool-animator advances at a fixed rate.

#include <memory>
#include <string_view>
#include <vector>

#include "render/droplet/droplet_simulation.hpp"
#include "render/effect.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

inline constexpr std::string_view kDropletFlowType = "droplet_flow";

class BumpSurface;

class DropletFlow final : public Effect {
 public:
  DropletFlow(std::string pool, std::string surface_id, droplet::DropletPhysics physics, droplet::Spawning spawning,
              Color color);

  void connect(const WorldParts& parts) override;
  void step(const SimulationInput& input) override;
  void apply(FrameState&) const override {}
  std::vector<std::string> data_pools() const override { return {pool_}; }
  void draw(const DrawContext& context) const override;

  // For droplet_trails: allocates the wet map and shows it on the surface. May be
  // called before or after connect().
  void enable_trails(std::uint32_t dry_ticks);
  // Throws SceneError if connect() has not run.
  const droplet::DropletSimulation& simulation() const;

 private:
  void attach_trails();

  std::string pool_, surface_id_;
  droplet::DropletPhysics physics_;
  droplet::Spawning spawning_;
  Color color_;
  BumpSurface* surface_ = nullptr;
  std::unique_ptr<droplet::DropletSimulation> simulation_;
  std::uint32_t trail_dry_ticks_ = 0;  // 0: no trails
  // GL state of draw(): the sprite program (made in the context of the first draw, and
  // again in another context) and the droplet centres, kept to avoid reallocating.
  mutable unsigned program_ = 0;
  mutable std::vector<float> draw_points_;
};

std::unique_ptr<Effect> make_droplet_flow(const EffectSpec& spec, const Scene& scene);

}  // namespace aquapool::render
