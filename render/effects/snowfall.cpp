#include "render/effects/snowfall.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/effects/snow_accumulation.hpp"
#include "render/error.hpp"
#include "render/json_reader.hpp"
#include "render/snow/flakes.hpp"
#include "render/snow/snow_state.hpp"

namespace aquapool::render {

namespace {

struct Settings {
  snow::FlakeSettings flakes;
  std::string pool = "snow";
  double flake_size = 0.05;
  std::uint64_t max_tick = 1'000'000;
  std::string path;
};

class Snowfall final : public Effect {
 public:
  explicit Snowfall(Settings settings)
      : settings_(std::move(settings)), system_(std::make_unique<snow::FlakeSystem>(settings_.flakes)) {}

  void connect(const WorldParts& parts) override {
    const auto found = parts.effects_of_type<SnowAccumulation>();
    if (found.size() != 1) {
      throw SceneError(settings_.path + ": snowfall needs exactly one snow_accumulation effect to land in, found " +
                       std::to_string(found.size()));
    }
    accumulation_ = found.front();
  }

  void step(const SimulationInput& input) override {
    const std::uint64_t target = std::min(input.tick, settings_.max_tick);
    if (target < system_->tick()) {
      system_ = std::make_unique<snow::FlakeSystem>(settings_.flakes);
      accumulation_->reset();
    }
    snow::SnowField& field = accumulation_->field();
    while (system_->tick() < target) system_->step(field);
  }

  void apply(FrameState&) const override {}
  std::vector<std::string> data_pools() const override { return {settings_.pool}; }

  // The flakes and the snow they landed; the accumulation effect keeps no state of
  // its own that snowfall does not write.
  std::optional<std::uint64_t> checkpoint_seed() const override { return settings_.flakes.seed; }
  std::vector<std::byte> save_state() const override {
    return snow::encode_snow_state(*system_, accumulation_->field());
  }
  void restore_state(std::span<const std::byte> state, const std::string& path) override {
    snow::apply_snow_state(snow::decode_snow_state(state, accumulation_->field(), path), *system_,
                           accumulation_->field());
  }

  void draw(const DrawContext& context) const override {
    const std::vector<snow::Flake>& flakes = system_->flakes();
    if (flakes.empty()) return;
    const Eigen::Vector3f right = (context.camera.screen_right * (settings_.flake_size / 2)).cast<float>();
    const Eigen::Vector3f up = (context.camera.screen_up * (settings_.flake_size / 2)).cast<float>();
    quads_.resize(flakes.size() * 12);
    float* q = quads_.data();
    for (const snow::Flake& f : flakes) {
      const Eigen::Vector3f c(f.x, f.y, f.z);
      const std::array<Eigen::Vector3f, 4> corners{c - right - up, c + right - up, c + right + up, c - right + up};
      for (const Eigen::Vector3f& corner : corners) {
        *q++ = corner[0];
        *q++ = corner[1];
        *q++ = corner[2];
      }
    }
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);  // flakes hide behind the street, not behind each other
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 1.0f, 1.0f, 0.85f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, quads_.data());
    glDrawArrays(GL_QUADS, 0, static_cast<GLsizei>(flakes.size() * 4));
    glDisableClientState(GL_VERTEX_ARRAY);
  }

 private:
  Settings settings_;
  std::unique_ptr<snow::FlakeSystem> system_;
  SnowAccumulation* accumulation_ = nullptr;
  mutable std::vector<float> quads_;  // billboard corners, reused from frame to frame
};

}  // namespace

std::unique_ptr<Effect> make_snowfall(const EffectSpec& spec, const Scene&) {
  JsonReader r(spec.params, spec.path);
  Settings s;
  s.path = spec.path;
  snow::FlakeSettings& f = s.flakes;
  s.pool = r.string("pool", s.pool);
  if (s.pool.empty()) r.fail("pool", "must name a data pool, got \"\"");
  f.seed = r.integer("seed", 0, UINT32_MAX, 1);
  f.flakes = r.integer("flakes", 0, snow::kMaxFlakes, 2000);
  f.intensity_m_per_hour = r.number("intensity", f.intensity_m_per_hour);
  if (!(f.intensity_m_per_hour >= 0 && f.intensity_m_per_hour <= 100)) {
    r.fail("intensity", "must be in [0, 100] m of snow per hour, got " + std::to_string(f.intensity_m_per_hour));
  }
  f.seconds_per_tick = r.positive("seconds_per_tick", f.seconds_per_tick);
  if (f.seconds_per_tick > 60) r.fail("seconds_per_tick", "must be ≤ 60, got " + std::to_string(f.seconds_per_tick));
  f.fall_speed = r.positive("fall_speed", f.fall_speed);
  if (f.fall_speed > 20) r.fail("fall_speed", "must be ≤ 20 m/s, got " + std::to_string(f.fall_speed));
  f.flutter = r.number("flutter", f.flutter);
  if (!(f.flutter >= 0 && f.flutter <= 5)) r.fail("flutter", "must be in [0, 5] m/s, got " + std::to_string(f.flutter));
  s.flake_size = r.positive("flake_size", s.flake_size);
  if (s.flake_size > 1) r.fail("flake_size", "must be ≤ 1 m, got " + std::to_string(s.flake_size));
  s.max_tick = r.integer("max_tick", 0, 100'000'000, 1'000'000);
  r.finish({"type"});
  try {
    return std::make_unique<Snowfall>(std::move(s));
  } catch (const std::invalid_argument& e) {
    throw SceneError(spec.path + ": " + e.what());
  }
}

}  // namespace aquapool::render
