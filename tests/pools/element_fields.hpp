#pragma once
// The elements have no operator== of their own; comparing their fields as tuples
// lets a failing test print which value differs.

#include <tuple>

#include "pools/elements.hpp"

namespace aquapool::pools::testing {

inline auto fields(const ProjectorElement& e) {
  return std::tie(e.eye, e.lower_left, e.lower_right, e.upper_left, e.near_plane, e.far_plane, e.eye_separation,
                  e.sensor, e.head_to_eye);
}

inline auto fields(const Channel& c) { return std::tie(c.x, c.y, c.width, c.height, c.eye, c.projector); }

inline bool same(const PipeElement& a, const PipeElement& b) {
  if (std::tie(a.width, a.height, a.channel_count) != std::tie(b.width, b.height, b.channel_count)) return false;
  for (std::size_t i = 0; i < kMaxChannels; ++i) {
    if (fields(a.channels[i]) != fields(b.channels[i])) return false;
  }
  return true;
}

inline auto fields(const SensorElement& e) {
  return std::tie(e.id, e.buttons, e.timestamp_ns, e.position, e.orientation, e.valuators);
}

inline ProjectorElement sample_projector() {
  return {.eye = {0.1f, 1.7f, 2.5f},
          .lower_left = {-2, 0, -1},
          .lower_right = {2, 0, -1},
          .upper_left = {-2, 1.5f, -1},
          .near_plane = 0.05f,
          .far_plane = 500,
          .eye_separation = 0.063f,
          .sensor = 3,
          .head_to_eye = {0, -0.1f, 0.08f}};
}

inline PipeElement sample_pipe() {
  PipeElement e{.width = 1920, .height = 1080, .channel_count = 2, .channels = {}};
  e.channels[0] = {.x = 0, .y = 0, .width = 960, .height = 1080, .eye = Eye::Left, .projector = 1};
  e.channels[1] = {.x = 960, .y = 0, .width = 960, .height = 1080, .eye = Eye::Right, .projector = 2};
  return e;
}

inline SensorElement sample_sensor() {
  return {.id = 17,
          .buttons = 0b1011,
          .timestamp_ns = -5'000'000'000,
          .position = {0.5f, 1.6f, -0.25f},
          .orientation = {0, 0.7071068f, 0, 0.7071068f},
          .valuators = {0.25f, -1, 1, 0, 0, 0, 0, 0.5f}};
}

}  // namespace aquapool::pools::testing
