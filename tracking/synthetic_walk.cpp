#include "tracking/synthetic_walk.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace aquapool::tracking {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kGaitHz = 1.8;          // steps per second of a relaxed walk
constexpr double kGaitBob = 0.02;        // metres the head rises and falls per step
constexpr double kNodRad = 0.15;         // amplitude of looking up and down

Eigen::Vector3d read_vec3(const nlohmann::json& json, const char* field, const Eigen::Vector3d& fallback,
                          const std::string& path) {
  if (!json.contains(field)) return fallback;
  const auto& v = json.at(field);
  if (!v.is_array() || v.size() != 3) throw TrackingError(path + "." + field + ": expected an array of 3 numbers");
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    if (!v[static_cast<std::size_t>(i)].is_number()) throw TrackingError(path + "." + field + ": expected numbers");
    out[i] = v[static_cast<std::size_t>(i)].get<double>();
    if (!std::isfinite(out[i])) throw TrackingError(path + "." + field + ": not finite");
  }
  return out;
}

}  // namespace

WalkSpec walk_spec_from_json(const nlohmann::json& json, std::uint64_t seed, const std::string& path) {
  if (!json.is_object()) throw TrackingError(path + ": expected an object");
  WalkSpec spec;
  spec.seed = seed;
  spec.centre = read_vec3(json, "centre", spec.centre, path);
  spec.look_at = read_vec3(json, "look_at", spec.look_at, path);
  if (json.contains("radius")) {
    const auto& r = json.at("radius");
    if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number()) {
      throw TrackingError(path + ".radius: expected [rx, rz]");
    }
    spec.radius = {r[0].get<double>(), r[1].get<double>()};
    if (!(spec.radius.minCoeff() >= 0) || !std::isfinite(spec.radius.maxCoeff())) {
      throw TrackingError(path + ".radius: must be finite and ≥ 0");
    }
  }
  if (json.contains("head_turn_deg")) {
    const auto& d = json.at("head_turn_deg");
    if (!d.is_number() || !std::isfinite(d.get<double>())) throw TrackingError(path + ".head_turn_deg: expected a number");
    spec.head_turn_rad = d.get<double>() * std::numbers::pi / 180;
  }
  return spec;
}

SyntheticWalk::SyntheticWalk(const WalkSpec& spec) : spec_(spec) {
  // The seed picks each motion's pace and phase; the ranges are those of a person
  // pacing slowly (a lap in 4–8 s) and glancing about (a turn every 2–4 s).
  std::mt19937_64 random(spec.seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(random() >> 11) / static_cast<double>(1ULL << 53);
  };
  fx_ = uniform(0.12, 0.25);
  fz_ = uniform(0.12, 0.25);
  fturn_ = uniform(0.25, 0.5);
  fnod_ = uniform(0.1, 0.3);
  px_ = uniform(0, kTwoPi);
  pz_ = uniform(0, kTwoPi);
  pturn_ = uniform(0, kTwoPi);
  pnod_ = uniform(0, kTwoPi);
}

Pose SyntheticWalk::at(double t) const {
  Pose pose;
  pose.position = spec_.centre + Eigen::Vector3d(spec_.radius.x() * std::sin(kTwoPi * fx_ * t + px_),
                                                 kGaitBob * std::sin(kTwoPi * kGaitHz * t),
                                                 spec_.radius.y() * std::sin(kTwoPi * fz_ * t + pz_));
  // Face look_at (the head's −z towards it), then glance left/right and up/down.
  const Eigen::Vector3d to_target = spec_.look_at - pose.position;
  const double facing = std::atan2(-to_target.x(), -to_target.z());
  const double yaw = facing + spec_.head_turn_rad * std::sin(kTwoPi * fturn_ * t + pturn_);
  const double pitch = kNodRad * std::sin(kTwoPi * fnod_ * t + pnod_);
  pose.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX());
  return pose;
}

}  // namespace aquapool::tracking
