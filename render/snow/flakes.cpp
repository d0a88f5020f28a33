#include "render/snow/flakes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace aquapool::render::snow {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("snowfall " + what);
}

bool positive(double v) { return std::isfinite(v) && v > 0; }

// splitmix64: a counter-based generator, so flake k of tick t is the same wherever
// and whenever it is computed.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

}  // namespace

FlakeSystem::FlakeSystem(const FlakeSettings& settings) : s_(settings) {
  require(s_.flakes <= kMaxFlakes, "flakes must be ≤ " + std::to_string(kMaxFlakes) + ", got " + std::to_string(s_.flakes));
  require(std::isfinite(s_.intensity_m_per_hour) && s_.intensity_m_per_hour >= 0,
          "intensity must be finite and ≥ 0, got " + std::to_string(s_.intensity_m_per_hour));
  require(positive(s_.seconds_per_tick), "seconds per tick must be finite and > 0");
  require(positive(s_.fall_speed), "fall speed must be finite and > 0");
  require(std::isfinite(s_.flutter) && s_.flutter >= 0, "flutter must be finite and ≥ 0");
  require(positive(s_.sky_size_x) && positive(s_.sky_size_z), "sky size must be finite and > 0");
  require(std::isfinite(s_.sky_min_x) && std::isfinite(s_.sky_min_z) && std::isfinite(s_.floor_y) &&
              std::isfinite(s_.sky_height) && s_.sky_height > s_.floor_y,
          "sky height must be finite and above the floor");
  const double fall_per_tick = s_.fall_speed * s_.seconds_per_tick;
  lifetime_ticks_ = std::max(1.0, (s_.sky_height - s_.floor_y) / fall_per_tick);
  births_per_tick_ = s_.flakes / lifetime_ticks_;
  // The snow volume one tick brings down on the sky rectangle, shared by its flakes.
  const double volume_per_tick =
      s_.intensity_m_per_hour / 3600.0 * s_.seconds_per_tick * s_.sky_size_x * s_.sky_size_z;
  volume_per_flake_ = births_per_tick_ > 0 ? volume_per_tick / births_per_tick_ : 0;
  flakes_.reserve(s_.flakes + static_cast<std::size_t>(births_per_tick_) + 2);
  // Warm-up: the ticks before 0, so the sky is full when the snow starts to settle.
  const auto warm_up = static_cast<std::int64_t>(std::ceil(lifetime_ticks_));
  for (std::int64_t t = -warm_up; t < 0; ++t) {
    advance(nullptr);
    birth(t);
  }
  ++live_;
}

FlakeSystem::~FlakeSystem() { --live_; }

float FlakeSystem::deposit_per_flake(double cell_area) const {
  return static_cast<float>(volume_per_flake_ / cell_area);
}

void FlakeSystem::restore(FlakeState state) {
  require(state.flakes.size() <= kMaxFlakes, "state holds " + std::to_string(state.flakes.size()) +
                                                 " flakes, more than " + std::to_string(kMaxFlakes));
  tick_ = state.tick;
  landed_ = state.landed;
  missed_ = state.missed;
  flakes_ = std::move(state.flakes);
}

void FlakeSystem::step(SnowField& field) {
  advance(&field);
  field.settle();
  birth(static_cast<std::int64_t>(tick_));
  ++tick_;
}

void FlakeSystem::advance(SnowField* field) {
  const auto dt = static_cast<float>(s_.seconds_per_tick);
  const auto fall = static_cast<float>(s_.fall_speed) * dt;
  const auto sway = static_cast<float>(s_.flutter) * dt;
  const auto floor = static_cast<float>(s_.floor_y);
  const float turn = 1.7f * dt;  // flutter angular speed, rad per simulated second
  std::size_t kept = 0;
  for (Flake f : flakes_) {
    f.y -= fall;
    f.phase += turn;
    f.x += sway * std::sin(f.phase);
    f.z += sway * std::cos(1.3f * f.phase);
    if (field) {
      if (const auto at = field->landing(f.x, f.y, f.z)) {
        const SnowCover& cover = field->cover(at->cover);
        field->deposit(*at, deposit_per_flake(cover.cell_area(at->point)));
        ++landed_;
        continue;
      }
    }
    if (f.y < floor) {
      if (field) ++missed_;
      continue;
    }
    flakes_[kept++] = f;
  }
  flakes_.resize(kept);
}

void FlakeSystem::birth(std::int64_t tick) {
  // floor((t + 1) r) − floor(t r) flakes at tick t: the count over any span of ticks is
  // right to one flake, whatever the rate.
  const auto t = static_cast<double>(tick);
  const auto count = static_cast<std::int64_t>(std::floor((t + 1) * births_per_tick_) - std::floor(t * births_per_tick_));
  const std::uint64_t base = mix(s_.seed ^ mix(static_cast<std::uint64_t>(tick)));
  const double fall_per_tick = s_.fall_speed * s_.seconds_per_tick;
  for (std::int64_t k = 0; k < count; ++k) {
    const std::uint64_t key = base + 4 * static_cast<std::uint64_t>(k);
    Flake f;
    f.x = static_cast<float>(s_.sky_min_x + s_.sky_size_x * unit(mix(key)));
    f.z = static_cast<float>(s_.sky_min_z + s_.sky_size_z * unit(mix(key + 1)));
    // Spread over one tick's fall, so a tick's flakes are not one flat sheet.
    f.y = static_cast<float>(s_.sky_height - fall_per_tick * unit(mix(key + 2)));
    f.phase = static_cast<float>(2 * std::numbers::pi * unit(mix(key + 3)));
    flakes_.push_back(f);
  }
}

}  // namespace aquapool::render::snow
