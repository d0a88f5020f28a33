#pragma once
// A seeded synthetic user: paces an ellipse-like Lissajous path around a spot of the
// room, bobs with his gait and turns his head around the direction of a point he
// watches. The path is analytic, so the bench knows the true pose at any instant and
// can score a prediction against it.

#include <cstdint>

#include <nlohmann/json.hpp>

#include "tracking/pose.hpp"

namespace aquapool::tracking {

struct WalkSpec {
  Eigen::Vector3d centre{0, 0.5, 0};   // where the head paces around, world units
  Eigen::Vector2d radius{0.5, 0.5};    // half extent of the pacing in x and z
  Eigen::Vector3d look_at{0, 0, 0};    // the point the head turns around
  double head_turn_rad = 0.5;          // amplitude of the head's yaw around look_at
  std::uint64_t seed = 1;
};

// Reads {"centre": [x,y,z], "radius": [rx,rz], "look_at": [x,y,z], "head_turn_deg": d}
// (every field optional); `path` prefixes the messages. Throws TrackingError naming
// the field for a wrong type, a non-finite value or a negative radius.
WalkSpec walk_spec_from_json(const nlohmann::json& json, std::uint64_t seed, const std::string& path);

class SyntheticWalk {
 public:
  explicit SyntheticWalk(const WalkSpec& spec);
  // The head's pose `seconds` after the walk started; deterministic in (spec, seconds).
  Pose at(double seconds) const;

 private:
  WalkSpec spec_;
  double fx_, fz_, fturn_, fnod_;     // frequencies, Hz
  double px_, pz_, pturn_, pnod_;     // phases, rad
};

}  // namespace aquapool::tracking
