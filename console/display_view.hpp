#pragma once
// What the console says about one display at one instant: the fields of its line on
// the page and of its object in /api/displays, worked out from a DisplayReading and
// the time, so the rules are unit-testable without a tap or a socket.
//
//   fps           — frames per second over the frame records the reading holds
//                   (the node's own figure when its status is there);
//   sync          — the node's status says; without it the frame says only whether
//                   it drew with a locked budget ("locked") or not ("");
//   state_age_ms  — how old the drawn state was when shown: present − commit stamp
//                   (one host: one clock; across hosts the agent's readings will carry
//                   the clock offset);
//   stale         — no frame, no new frame for `stale_after`, or the node said it stopped;
//   sensor_stale  — the head sample drawn was older than `sensor_stale_after` when shown.

#include <chrono>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "console/console_room.hpp"
#include "console/display_source.hpp"

namespace aquapool::console {

struct HealthRules {
  std::chrono::nanoseconds stale_after = std::chrono::seconds(1);
  std::chrono::nanoseconds sensor_stale_after = std::chrono::milliseconds(500);  // the node's --sensor-stale-ms default
};

struct DisplayView {
  std::string name{}, host{};
  bool has_frame = false;
  std::uint64_t frame = 0;
  std::int64_t present_time_ns = 0;  // CLOCK_MONOTONIC of the console's host
  double fps = 0;
  std::string sync{};
  std::uint64_t version = 0;
  double state_age_ms = 0;
  bool head_tracked = false;
  double sensor_age_ms = 0;
  bool sensor_stale = false;
  bool stale = true;
  bool out_of_step = false;  // set by the StepWatch
  std::string problem{};
};

DisplayView view_of(const ConsoleDisplay& display, const DisplayReading& reading, std::int64_t now_ns,
                    const HealthRules& rules);

// The object /api/displays lists and the page shows; field names are the API.
nlohmann::json to_json(const DisplayView& view);

}  // namespace aquapool::console
