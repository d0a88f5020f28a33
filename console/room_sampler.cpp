#include "console/room_sampler.hpp"

#include "console/thumbnail.hpp"

namespace aquapool::console {

RoomSampler::RoomSampler(ConsoleRoom room, DisplaySource& source, HealthRules rules)
    : room_(std::move(room)), source_(source), rules_(rules), frames_(room_.displays.size()),
      jpegs_(room_.displays.size()) {
  for (const auto& d : room_.displays) views_.push_back(view_of(d, DisplayReading{.problem = "not read yet"}, 0, rules_));
}

void RoomSampler::sample(std::int64_t now_ns) {
  std::vector<std::vector<node::FrameInfo>> recent;
  for (std::size_t i = 0; i < room_.displays.size(); ++i) {
    auto reading = source_.read(room_.displays[i].name);
    views_[i] = view_of(room_.displays[i], reading, now_ns, rules_);
    if (reading.frame) frames_[i] = std::make_shared<const node::TappedFrame>(std::move(*reading.frame));
    recent.push_back(std::move(reading.recent));
  }
  steps_.check(views_, recent, now_ns);
}

std::optional<std::size_t> RoomSampler::find(std::string_view name) const {
  for (std::size_t i = 0; i < room_.displays.size(); ++i) {
    if (room_.displays[i].name == name) return i;
  }
  return std::nullopt;
}

Jpeg RoomSampler::thumbnail(std::size_t index, std::uint32_t width) {
  const auto& frame = frames_.at(index);
  if (!frame) return nullptr;
  const std::uint32_t w = thumbnail_width(width, frame->width);
  auto& cached = jpegs_[index][w];
  if (!cached.second || cached.first != frame->info.frame) {
    cached = {frame->info.frame, std::make_shared<const std::vector<std::uint8_t>>(encode_thumbnail(*frame, w))};
  }
  return cached.second;
}

nlohmann::json RoomSampler::displays_json() const {
  nlohmann::json displays = nlohmann::json::array();
  for (std::size_t i = 0; i < views_.size(); ++i) {
    auto d = to_json(views_[i]);
    d["column"] = room_.displays[i].place.column;
    d["row"] = room_.displays[i].place.row;
    displays.push_back(std::move(d));
  }
  const auto& c = steps_.count();
  return {{"columns", room_.columns},
          {"rows", room_.rows},
          {"plan_view", room_.plan_view},
          {"displays", displays},
          {"out_of_step",
           {{"last_minute", c.out_of_step_last_minute},
            {"checks_last_minute", c.checks_last_minute},
            {"total", c.out_of_step_total},
            {"checks_total", c.checks_total}}}};
}

}  // namespace aquapool::console
