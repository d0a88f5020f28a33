#pragma once
// The droplets of a scene as a deterministic function of (scene, seed, tick): droplets
// appear along the top edge at a rate, run down under DropletPhysics, and leave at the
// plane's edges or after lifetime_ticks (they dry up). GL-free.
//
// Each tick's new droplets come from an RNG seeded with (seed, tick) alone, and a
// droplet never sees another, so the state at tick T holds exactly the droplets born
// in (T − lifetime, T], each stepped T − birth times. advance_to(T) therefore never
// simulates more than the window lifetime_ticks (+ the wet map's dry_ticks) back: a
// node that joins late or skips ticks reaches the same state, bit for bit, as one that
// stepped every tick, at a bounded cost.
// Thread safety: none.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "render/droplet/bump_map.hpp"
#include "render/droplet/droplet_physics.hpp"
#include "render/droplet/wet_map.hpp"

namespace aquapool::render::droplet {

struct Spawning {
  double rate_per_second = 60;         // mean new droplets per second of simulated time
  std::uint32_t initial = 0;           // extra droplets at tick 0, anywhere on the plane
  std::uint32_t lifetime_ticks = 1800;
  std::uint64_t seed = 1;

  // Throws SceneError "<prefix>.<field>: ...".
  void validate(const std::string& prefix) const;
};

class DropletSimulation {
 public:
  DropletSimulation(std::shared_ptr<const BumpMap> bumps, PlaneFrame plane, DropletPhysics physics, Spawning spawning);

  // Allocates the trail map (same texels as the bump map); until then none exists and
  // nothing is marked. Resets the state, so the next advance_to starts afresh.
  void enable_wet_map(std::uint32_t dry_ticks);
  const WetMap* wet_map() const { return wet_.get(); }

  // Brings the state to `tick`; a tick below the current one starts afresh. Idempotent.
  void advance_to(std::uint64_t tick);

  std::span<const Droplet> droplets() const { return droplets_; }
  std::optional<std::uint64_t> tick() const { return tick_; }
  const PlaneFrame& plane() const { return plane_; }
  const DropletPhysics& physics() const { return physics_; }
  const BumpMap& bumps() const { return *bumps_; }
  // How many ticks advance_to has stepped in all (to test the catch-up bound).
  std::uint64_t ticks_simulated() const { return ticks_simulated_; }

 private:
  std::uint64_t window() const;
  void reset_to(std::uint64_t tick);  // empty plane, then the droplets born at `tick`
  void step_once();                    // tick_ → tick_ + 1
  void spawn(std::uint64_t tick);
  void mark_wet();

  std::shared_ptr<const BumpMap> bumps_;
  PlaneFrame plane_;
  DropletPhysics physics_;
  Spawning spawning_;
  std::unique_ptr<WetMap> wet_;
  std::vector<Droplet> droplets_;
  std::optional<std::uint64_t> tick_;
  std::uint64_t ticks_simulated_ = 0;
};

}  // namespace aquapool::render::droplet
