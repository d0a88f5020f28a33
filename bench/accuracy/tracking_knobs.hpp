#pragma once
// The head-tracking knob: prediction (none, constant velocity, constant acceleration) ×
// horizon, scored against the true path of the AQUA room's first synthetic walker
// (tracking/prediction_score.hpp, whose reference is tested on a constant-velocity
// path). The time is what one prediction with its eyes costs; the horizon is the
// motion-to-photon latency the prediction bridges, which the sync mode sets.

#include <filesystem>
#include <vector>

#include "bench/accuracy/accuracy_row.hpp"

namespace aquapool::bench::accuracy {

struct TrackingKnobOptions {
  std::filesystem::path config;  // deploy/aqua-room.json: its 'tracking' section and sensor 0's projector
  std::vector<double> horizons_ms{0, 20, 50, 100};
  double walk_seconds = 20;
  double noise_mm = 0.5;  // as aquapool-bench tracking
};

std::vector<AccuracyRow> tracking_rows(const TrackingKnobOptions& options);

}  // namespace aquapool::bench::accuracy
