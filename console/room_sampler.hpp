#pragma once
// The console's view of the whole room at one instant: reads every display from its
// DisplaySource, works out each one's health (display_view.hpp) and whether the room
// is in step (step_watch.hpp), and keeps each display's newest frame for the page's
// thumbnails and frame.jpg. Thumbnails are encoded once per frame and width, however
// many browsers ask.
//
// Socket-free: the caller passes the time. Not thread-safe; the console's I/O thread
// owns it.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "console/console_room.hpp"
#include "console/display_source.hpp"
#include "console/display_view.hpp"
#include "console/step_watch.hpp"

namespace aquapool::console {

using Jpeg = std::shared_ptr<const std::vector<std::uint8_t>>;

class RoomSampler {
 public:
  RoomSampler(ConsoleRoom room, DisplaySource& source, HealthRules rules = {});

  // Reads every display once.
  void sample(std::int64_t now_ns);

  const ConsoleRoom& room() const { return room_; }
  const std::vector<DisplayView>& views() const { return views_; }
  const StepCount& step_count() const { return steps_.count(); }
  // Index of the display named `name`; nullopt if the room has none.
  std::optional<std::size_t> find(std::string_view name) const;
  // The newest frame of display `index` as a JPEG `width` wide (thumbnail_width);
  // null when it has shown none. Throws nothing for a display that went away: its last
  // frame stays until a new one comes.
  Jpeg thumbnail(std::size_t index, std::uint32_t width);

  // /api/displays: {"columns", "rows", "plan_view", "displays": [... with "column"
  // and "row" ...], "out_of_step": {"last_minute", "checks_last_minute", "total",
  // "checks_total"}}.
  nlohmann::json displays_json() const;

 private:
  ConsoleRoom room_;
  DisplaySource& source_;
  HealthRules rules_;
  StepWatch steps_;
  std::vector<DisplayView> views_;
  std::vector<std::shared_ptr<const node::TappedFrame>> frames_;
  // Per display: the frame number and width of the cached encodings.
  std::vector<std::map<std::uint32_t, std::pair<std::uint64_t, Jpeg>>> jpegs_;
};

}  // namespace aquapool::console
