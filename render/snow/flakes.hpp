#pragma once
// Snowfall as a particle system, one particle per flake (§3 of the snow paper). Flakes
// are born at random over the sky rectangle, fall at a constant speed with a little
// sideways flutter, and a flake at or below the snow under it raises the nearest point
// of that cover by its share of the snow and dies; a flake below every cover dies at
// the floor.
//
// Deterministic: the flakes born at tick t are a function of (seed, t) alone (a
// counter-based hash, not a stateful generator), and step() does the same float
// operations in the same order on every machine running this build, so nodes that
// stepped through the same ticks hold identical flakes and identical snow. The sky is
// full at tick 0 (warm-up ticks that deposit nothing), the ground bare.
// Thread safety: none.

#include <atomic>
#include <cstdint>
#include <vector>

#include "render/snow/snow_field.hpp"

namespace aquapool::render::snow {

struct FlakeSettings {
  std::uint64_t seed = 1;
  std::uint32_t flakes = 2000;        // flakes in the air in steady snowfall
  double intensity_m_per_hour = 0.3;  // depth of fallen snow per simulated hour on open ground
  double seconds_per_tick = 0.1;      // simulated seconds per simulation tick
  double fall_speed = 1.0;            // m per simulated second
  double flutter = 0.15;              // sideways sway amplitude, m per simulated second
  double sky_min_x = -12, sky_min_z = -6, sky_size_x = 24, sky_size_z = 20;
  double sky_height = 10;  // flakes are born this high
  // A flake below this that landed nowhere dies: the ground, so that a flake that
  // missed a cover cannot drift under its edge and land there from below.
  double floor_y = 0;
};

// Upper bound of flakes alive at once (the renderer and the bench size for it).
inline constexpr std::uint32_t kMaxFlakes = 1'000'000;

struct Flake {
  float x = 0, y = 0, z = 0;
  float phase = 0;  // of the flutter, radians
};

// What a checkpoint keeps of a flake system: the rest follows from its settings.
struct FlakeState {
  std::uint64_t tick = 0, landed = 0, missed = 0;
  std::vector<Flake> flakes;  // in the order they are stepped: the deposits' order
};

class FlakeSystem {
 public:
  // Throws std::invalid_argument naming the value: non-finite or non-positive speeds,
  // tick length or sky size, negative intensity or flutter, more than kMaxFlakes.
  explicit FlakeSystem(const FlakeSettings& settings);
  ~FlakeSystem();
  FlakeSystem(const FlakeSystem&) = delete;
  FlakeSystem& operator=(const FlakeSystem&) = delete;

  // Advances from tick() to tick() + 1: moves every flake, lands those that reached a
  // cover of `field` (then applies its kerb rule), births this tick's flakes.
  void step(SnowField& field);
  std::uint64_t tick() const { return tick_; }
  const std::vector<Flake>& flakes() const { return flakes_; }

  // Depth one flake adds to a point whose cell is `cell_area` m² (SnowCover::cell_area).
  float deposit_per_flake(double cell_area) const;
  std::uint64_t landed() const { return landed_; }
  std::uint64_t missed() const { return missed_; }
  double lifetime_ticks() const { return lifetime_ticks_; }

  // For a checkpoint (snow_state.hpp): putting a state back exactly. Throws
  // std::invalid_argument for more than kMaxFlakes flakes.
  void restore(FlakeState state);

  // How many flake systems exist in this process: lets a test prove that a scene
  // without snowfall builds none.
  static int live_count() { return live_.load(); }

 private:
  void advance(SnowField* field);
  void birth(std::int64_t tick);

  FlakeSettings s_;
  double lifetime_ticks_ = 0, births_per_tick_ = 0, volume_per_flake_ = 0;
  std::uint64_t tick_ = 0, landed_ = 0, missed_ = 0;
  std::vector<Flake> flakes_;
  static inline std::atomic<int> live_{0};
};

}  // namespace aquapool::render::snow
