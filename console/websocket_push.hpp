#pragma once
// What the console pushes to a page over its WebSocket, at most once a sampling tick
// (ten a second):
//
//   text    the room message: /api/displays's JSON (room_sampler.hpp)
//   binary  a thumbnail: u32 little-endian length N, N bytes of JSON header
//           {"display", "frame", "present_time_ns", "monotonic_ns", "epoch_ms"},
//           then the JPEG. monotonic_ns and epoch_ms are this host's CLOCK_MONOTONIC
//           and wall clock at sending, so a page on the same host can turn the present
//           stamp into its own clock (glass-to-page latency).
//
// Socket-free: ThumbnailPlan remembers what one page was sent, and says what it needs
// next. The console's I/O thread owns each plan.

#include <cstdint>
#include <string>
#include <vector>

#include "console/room_sampler.hpp"

namespace aquapool::console {

struct PushClock {
  std::int64_t monotonic_ns = 0;
  double epoch_ms = 0;
};

std::string room_message(const RoomSampler& sampler);
std::vector<std::uint8_t> thumbnail_message(const DisplayView& view, const std::vector<std::uint8_t>& jpeg,
                                            const PushClock& clock);

class ThumbnailPlan {
 public:
  explicit ThumbnailPlan(std::uint32_t width) : width_(width) {}

  std::uint32_t width() const { return width_; }
  // A new width from the page (it was resized): every display is sent again.
  void resize(std::uint32_t width);
  // The displays whose newest frame this page has not been sent yet.
  std::vector<std::size_t> due(const RoomSampler& sampler) const;
  void sent(std::size_t display, std::uint64_t frame);

 private:
  std::uint32_t width_;
  std::vector<std::int64_t> sent_frames_;  // per display; -1: none yet
};

}  // namespace aquapool::console
