#pragma once
// A fault script: timed steps that change a relay's FaultState or cut its
// connections, optionally repeating. Text form, one step per line ('#' starts a
// comment), times in milliseconds from the script's start:
//
//   0     delay 75 50     # delay 75 ms, jitter ±50 ms
//   1000  drop 0.5        # lose half the chunks (optional 3rd field: RTO in ms)
//   2000  drop 0
//   2000  blackhole on
//   3000  blackhole off
//   3000  throttle 100000 # bytes per second and direction; 0 = unlimited
//   4000  cut             # reset every open connection
//   5000  clear           # every condition back to none
//   loop  6000            # start over every 6000 ms (at least the last step's time)
//
// Parsing is strict: a bad line is an error naming the source, the line and what
// was wrong.

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "relay/fault_state.hpp"

namespace aquapool::relay {

struct FaultStep {
  enum class Action { Delay, Drop, Blackhole, Throttle, Cut, Clear };
  std::chrono::milliseconds at{0};
  Action action = Action::Clear;
  std::chrono::milliseconds delay{0}, jitter{0}, retransmit_timeout{200};
  double probability = 0.0;
  bool on = false;
  std::uint64_t bytes_per_s = 0;

  // Applies a condition step to `state`; Cut changes nothing here.
  void apply(FaultState& state) const;
  std::string describe() const;
};

struct FaultScript {
  std::vector<FaultStep> steps;  // by non-decreasing time
  std::optional<std::chrono::milliseconds> loop;
};

class FaultScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `source` names the text in errors (a file name). Throws FaultScriptError.
FaultScript parse_fault_script(const std::string& text, const std::string& source);
FaultScript load_fault_script(const std::string& path);

}  // namespace aquapool::relay
