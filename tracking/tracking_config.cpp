#include "tracking/tracking_config.hpp"

#include <cmath>
#include <fstream>

namespace aquapool::tracking {

TrackingConfig tracking_config_from_json(const nlohmann::json& section) {
  if (!section.is_object()) throw TrackingError("tracking: expected an object");
  TrackingConfig config;
  if (section.contains("pool")) {
    if (!section["pool"].is_string() || section["pool"].get<std::string>().empty()) {
      throw TrackingError("tracking.pool: expected a pool name");
    }
    config.pool = section["pool"].get<std::string>();
  }
  if (section.contains("rate_hz")) {
    const auto& r = section["rate_hz"];
    if (!r.is_number() || !(r.get<double>() >= 1 && r.get<double>() <= 1000)) {
      throw TrackingError("tracking.rate_hz: expected a number within 1..1000");
    }
    config.rate_hz = r.get<double>();
  }
  if (section.contains("seed")) {
    if (!section["seed"].is_number_unsigned()) throw TrackingError("tracking.seed: expected an unsigned integer");
    config.seed = section["seed"].get<std::uint64_t>();
  }
  if (!section.contains("users") || !section["users"].is_array() || section["users"].empty()) {
    throw TrackingError("tracking.users: expected a non-empty array of walks");
  }
  for (std::size_t i = 0; i < section["users"].size(); ++i) {
    config.users.push_back(
        walk_spec_from_json(section["users"][i], config.seed + i, "tracking.users[" + std::to_string(i) + "]"));
  }
  return config;
}

TrackingConfig load_tracking_config(const std::filesystem::path& cluster_config) {
  std::ifstream in(cluster_config);
  if (!in) throw TrackingError("cannot read cluster config " + cluster_config.string());
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw TrackingError(cluster_config.string() + ": not JSON: " + e.what());
  }
  if (!json.contains("tracking")) throw TrackingError(cluster_config.string() + ": no 'tracking' section");
  try {
    return tracking_config_from_json(json["tracking"]);
  } catch (const TrackingError& e) {
    throw TrackingError(cluster_config.string() + ": " + e.what());
  }
}

}  // namespace aquapool::tracking
