#include "render/droplet/droplet_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/error.hpp"

namespace aquapool::render::droplet {

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): a fixed, portable generator, so that every
// node and every build draws the same droplets for a (seed, tick).
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)

 private:
  std::uint64_t state_;
};

// Droplets born at `tick`: the floor of the rate's running total, so that any window
// of ticks gets rate × its length of them, to within one.
std::uint64_t births_at(double per_tick, std::uint64_t tick) {
  const auto total = [per_tick](std::uint64_t t) { return static_cast<std::uint64_t>(std::floor(per_tick * static_cast<double>(t))); };
  return total(tick + 1) - total(tick);
}

}  // namespace

void Spawning::validate(const std::string& prefix) const {
  if (!std::isfinite(rate_per_second) || rate_per_second < 0 || rate_per_second > 1e6) {
    throw SceneError(prefix + ".rate: must be in [0, 1e6] droplets per second, got " + std::to_string(rate_per_second));
  }
  if (lifetime_ticks == 0) throw SceneError(prefix + ".lifetime_ticks: must be >= 1");
}

DropletSimulation::DropletSimulation(std::shared_ptr<const BumpMap> bumps, PlaneFrame plane, DropletPhysics physics,
                                     Spawning spawning)
    : bumps_(std::move(bumps)), plane_(plane), physics_(physics), spawning_(spawning) {}

void DropletSimulation::enable_wet_map(std::uint32_t dry_ticks) {
  wet_ = std::make_unique<WetMap>(bumps_->width(), bumps_->height(), dry_ticks);
  tick_.reset();
}

std::uint64_t DropletSimulation::window() const {
  return std::uint64_t{spawning_.lifetime_ticks} + (wet_ ? wet_->dry_ticks() : 0);
}

void DropletSimulation::advance_to(std::uint64_t tick) {
  if (tick_ && *tick_ == tick) return;
  // Starting afresh at T − window gives the same state at T as having stepped from 0:
  // everything born earlier has left, and its trail has dried.
  const std::uint64_t start = tick > window() ? tick - window() : 0;
  if (!tick_ || *tick_ > tick || *tick_ < start) reset_to(start);
  while (*tick_ < tick) step_once();
}

void DropletSimulation::reset_to(std::uint64_t tick) {
  droplets_.clear();
  if (wet_) wet_->clear();
  tick_ = tick;
  ++ticks_simulated_;
  spawn(tick);
  mark_wet();
}

void DropletSimulation::step_once() {
  const std::uint64_t next = *tick_ + 1;
  for (Droplet& d : droplets_) step_tick(d, *bumps_, plane_, physics_);
  std::erase_if(droplets_, [&](const Droplet& d) {
    const Eigen::Vector2d st = plane_.coordinates(d.position);
    const bool off_plane = !(st.x() >= 0 && st.x() <= 1 && st.y() >= 0 && st.y() <= 1);
    return off_plane || next - d.birth_tick >= spawning_.lifetime_ticks;
  });
  tick_ = next;
  ++ticks_simulated_;
  spawn(next);
  mark_wet();
}

void DropletSimulation::spawn(std::uint64_t tick) {
  SplitMix rng(spawning_.seed ^ (tick * 0xD1B54A32D192ED03ull));
  const double margin_s = physics_.radius_m / plane_.size_m.x(), margin_t = physics_.radius_m / plane_.size_m.y();
  const auto add = [&](double s, double t) {
    droplets_.push_back({.position = plane_.point(s, t), .velocity = Eigen::Vector3d::Zero(), .birth_tick = tick});
  };
  const std::uint64_t born = births_at(spawning_.rate_per_second * physics_.tick_seconds, tick);
  for (std::uint64_t i = 0; i < born; ++i) {
    const double s = margin_s + (1 - 2 * margin_s) * rng.uniform();
    add(s, 1 - margin_t - 3 * margin_t * rng.uniform());  // a band just under the top edge
  }
  if (tick == 0) {
    for (std::uint32_t i = 0; i < spawning_.initial; ++i) {
      const double s = margin_s + (1 - 2 * margin_s) * rng.uniform();
      add(s, margin_t + (1 - 2 * margin_t) * rng.uniform());
    }
  }
}

void DropletSimulation::mark_wet() {
  if (!wet_) return;
  for (const Droplet& d : droplets_) wet_->mark(plane_.coordinates(d.position), physics_.radius_m, plane_.size_m, *tick_);
}

}  // namespace aquapool::render::droplet
