#pragma once
// The sensor binding, applied by the render node (docs/TRACKING.md says why there):
// a projector element that names a sensor has its eye follow that sensor's pose.

#include <optional>
#include <span>
#include <vector>

#include "pools/elements.hpp"
#include "tracking/pose.hpp"

namespace aquapool::tracking {

// What render_frame draws: a pipe and the projectors its channels name.
struct TrackedView {
  pools::PipeElement pipe;
  std::vector<pools::ProjectorElement> projectors;
};

// For every channel whose projector names a sensor with a pose in `poses` (indexed by
// sensor; nullopt: no valid sample yet), the channel gets a projector of its own whose
// eye is that channel's eye from eyes_of() (mono: the midpoint), shown as a mono
// channel, so the stereo baseline follows the head rather than the screen. The bound
// projector's own element gets the midpoint as its eye. A projector bound to a sensor
// without a pose, and every unbound projector, is left exactly as configured.
TrackedView bind_eyes(const pools::PipeElement& pipe, std::span<const pools::ProjectorElement> projectors,
                      std::span<const std::optional<Pose>> poses);

}  // namespace aquapool::tracking
