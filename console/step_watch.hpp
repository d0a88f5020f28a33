#pragma once
// Whether the room's displays are in step: at one present instant, do they show the
// same version? Each check takes the newest instant every live display has presented
// up to (the oldest of their newest frames), finds what each showed then from its
// recent frame records, and marks out of step the displays that did not show the
// version most of them showed (on a tie, the newest). A check with one display or none
// to compare says nothing. The watch counts, over the last minute, the checks that
// found the room out of step; a check at an instant already checked is not counted
// again, so the count does not depend on how often the console looks.
//
// Not thread-safe; the console's I/O thread owns it.

#include <cstdint>
#include <deque>
#include <vector>

#include "console/display_view.hpp"

namespace aquapool::console {

struct StepCount {
  std::uint64_t out_of_step_last_minute = 0;  // checks that found the room out of step
  std::uint64_t checks_last_minute = 0;
  std::uint64_t out_of_step_total = 0;
  std::uint64_t checks_total = 0;
};

class StepWatch {
 public:
  // `views[i]` and `recent[i]` describe the same display; sets views[i].out_of_step.
  // Stale displays take no part. `now_ns` ages the one-minute window.
  void check(std::vector<DisplayView>& views, const std::vector<std::vector<node::FrameInfo>>& recent,
             std::int64_t now_ns);
  const StepCount& count() const { return count_; }

 private:
  struct Check {
    std::int64_t at_ns;
    bool out_of_step;
  };
  std::deque<Check> last_minute_;
  std::vector<bool> marks_;  // the last check's out-of-step displays
  std::int64_t last_instant_ns_ = 0;
  StepCount count_;
};

}  // namespace aquapool::console
