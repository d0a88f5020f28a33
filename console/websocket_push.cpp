#include "console/websocket_push.hpp"

#include <nlohmann/json.hpp>

namespace aquapool::console {

std::string room_message(const RoomSampler& sampler) { return sampler.displays_json().dump(); }

std::vector<std::uint8_t> thumbnail_message(const DisplayView& view, const std::vector<std::uint8_t>& jpeg,
                                            const PushClock& clock) {
  const std::string header = nlohmann::json{{"display", view.name},
                                            {"frame", view.frame},
                                            {"present_time_ns", view.present_time_ns},
                                            {"monotonic_ns", clock.monotonic_ns},
                                            {"epoch_ms", clock.epoch_ms}}
                                 .dump();
  std::vector<std::uint8_t> out;
  out.reserve(4 + header.size() + jpeg.size());
  const auto n = static_cast<std::uint32_t>(header.size());
  for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<std::uint8_t>(n >> shift));
  out.insert(out.end(), header.begin(), header.end());
  out.insert(out.end(), jpeg.begin(), jpeg.end());
  return out;
}

void ThumbnailPlan::resize(std::uint32_t width) {
  width_ = width;
  sent_frames_.clear();
}

std::vector<std::size_t> ThumbnailPlan::due(const RoomSampler& sampler) const {
  std::vector<std::size_t> out;
  const auto& views = sampler.views();
  for (std::size_t i = 0; i < views.size(); ++i) {
    if (!views[i].has_frame) continue;
    if (i >= sent_frames_.size() || sent_frames_[i] != static_cast<std::int64_t>(views[i].frame)) out.push_back(i);
  }
  return out;
}

void ThumbnailPlan::sent(std::size_t display, std::uint64_t frame) {
  if (sent_frames_.size() <= display) sent_frames_.resize(display + 1, -1);
  sent_frames_[display] = static_cast<std::int64_t>(frame);
}

}  // namespace aquapool::console
