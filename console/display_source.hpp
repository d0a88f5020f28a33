#pragma once
// Where a console gets what each display shows: its newest frame, the recent frame
// records behind its health and, where it has it, the node's published status. The console does not care how they travel: the frame
// taps of its own host (TapDisplaySource) today, a host's agent (issue "Run a room
// across hosts") later; a source for that implements this interface and the rest of
// the console stays as it is.
//
// read() is called from the console's one I/O thread, ten times a second per display
// at most; it must not block for long (a tap read is a copy out of shared memory).

#include <optional>
#include <string>
#include <vector>

#include "node/frame_tap.hpp"
#include "node/node_status.hpp"

namespace aquapool::console {

struct DisplayReading {
  std::string host{};                      // where the display's node runs
  std::optional<node::TappedFrame> frame{};  // the newest frame; nullopt: none to show
  std::vector<node::FrameInfo> recent{};   // the frames behind it, oldest first (fps, the step check)
  std::optional<node::NodeStatus> status{};  // what the node publishes (fps, sync mode), where the source has it
  std::string problem{};                   // why there is no frame ("tap ... not found"); empty: none
};

class DisplaySource {
 public:
  virtual ~DisplaySource() = default;
  // The display named `display` right now. Never throws for a display that is gone:
  // that is a reading without a frame and with a problem.
  virtual DisplayReading read(const std::string& display) = 0;
};

}  // namespace aquapool::console
