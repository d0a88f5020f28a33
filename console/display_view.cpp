#include "console/display_view.hpp"

namespace aquapool::console {
namespace {

double fps_of(const std::vector<node::FrameInfo>& recent) {
  if (recent.size() < 2) return 0;
  const auto span = recent.back().present_time_ns - recent.front().present_time_ns;
  return span > 0 ? static_cast<double>(recent.size() - 1) * 1e9 / static_cast<double>(span) : 0;
}

double ms(std::int64_t ns) { return static_cast<double>(ns) / 1e6; }

}  // namespace

DisplayView view_of(const ConsoleDisplay& display, const DisplayReading& reading, std::int64_t now_ns,
                    const HealthRules& rules) {
  DisplayView v{.name = display.name, .host = reading.host, .problem = reading.problem};
  if (reading.status) {
    v.fps = reading.status->fps;
    v.sync = node::sync_mode_name(reading.status->sync);
  } else {
    v.fps = fps_of(reading.recent);
  }
  if (!reading.frame) return v;
  const auto& info = reading.frame->info;
  v.has_frame = true;
  v.frame = info.frame;
  v.present_time_ns = info.present_time_ns;
  v.version = info.version;
  if (!reading.status && info.budget_ns > 0) v.sync = "locked";
  v.state_age_ms = info.commit_time_ns > 0 ? ms(info.present_time_ns - info.commit_time_ns) : 0;
  v.head_tracked = info.sensor_time_ns != 0;
  if (v.head_tracked) {
    v.sensor_age_ms = ms(info.present_time_ns - info.sensor_time_ns);
    v.sensor_stale = info.present_time_ns - info.sensor_time_ns > rules.sensor_stale_after.count();
  }
  const bool stopped = reading.status && reading.status->stopped;
  v.stale = stopped || now_ns - info.present_time_ns > rules.stale_after.count();
  if (v.stale && v.problem.empty()) {
    v.problem = stopped ? "its node stopped" : "no new frame for " + std::to_string(static_cast<long long>(
                                                                         ms(now_ns - info.present_time_ns))) + " ms";
  }
  return v;
}

nlohmann::json to_json(const DisplayView& v) {
  nlohmann::json j = {{"name", v.name},
                      {"host", v.host},
                      {"fps", v.fps},
                      {"sync", v.sync},
                      {"stale", v.stale},
                      {"out_of_step", v.out_of_step},
                      {"problem", v.problem}};
  if (v.has_frame) {
    j["frame"] = v.frame;
    j["present_time_ns"] = v.present_time_ns;
    j["version"] = v.version;
    j["state_age_ms"] = v.state_age_ms;
    j["head_tracked"] = v.head_tracked;
    j["sensor_age_ms"] = v.sensor_age_ms;
    j["sensor_stale"] = v.sensor_stale;
  } else {
    for (const char* field : {"frame", "present_time_ns", "version", "state_age_ms", "sensor_age_ms"}) j[field] = nullptr;
    j["head_tracked"] = false;
    j["sensor_stale"] = false;
  }
  return j;
}

}  // namespace aquapool::console
