#pragma once
// The "tracking" section of a cluster config (deploy/aqua-room.json): which sensor pool
// the users' heads go to and how the synthetic walk moves them.
//
//   "tracking": {"pool": "sensors", "rate_hz": 60, "seed": 7,
//                "users": [{"centre": [..], "radius": [..], "look_at": [..], "head_turn_deg": 25}, ...]}
//
// User i is sensor i; user i's walk has seed `seed + i`.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tracking/synthetic_walk.hpp"

namespace aquapool::tracking {

struct TrackingConfig {
  std::string pool = "sensors";
  double rate_hz = 60;
  std::uint64_t seed = 1;
  std::vector<WalkSpec> users;
};

// Throws TrackingError naming the field ("tracking.users[1].radius: ...").
TrackingConfig tracking_config_from_json(const nlohmann::json& section);
// The section of a cluster config file; throws TrackingError if it has none.
TrackingConfig load_tracking_config(const std::filesystem::path& cluster_config);

}  // namespace aquapool::tracking
