#pragma once
// Scores a head-pose predictor against a known head path: samples the path at the
// tracker's rate with Gaussian sensor noise, aims each prediction `horizon` past its
// newest sample, and measures the predicted eye midpoint against the path's true one.
// The reference of the prediction rows of aquapool-bench tracking and accuracy; the
// path is a function so a test can hand it one with a closed-form answer (constant
// velocity: velocity prediction is exact, none lags by speed × horizon).

#include <cstdint>
#include <functional>
#include <vector>

#include "pools/elements.hpp"
#include "tracking/pose.hpp"
#include "tracking/prediction.hpp"

namespace aquapool::tracking {

using HeadPath = std::function<Pose(double seconds)>;

struct PredictionScoreSpec {
  double rate_hz = 60;       // sensor samples per second
  double noise_mm = 0;       // standard deviation of each position coordinate's noise
  std::uint64_t seed = 1;    // of the noise
  double seconds = 10;       // path time scored
  double horizon_ms = 0;     // how far past its newest sample each prediction aims
  int cost_passes = 1;       // timed passes over the samples; the median is the cost
};

struct PredictionScore {
  std::vector<double> errors_mm;  // one per prediction, in sample order
  double cost_ns = 0;             // median time of one prediction with its eyes
};

// Throws TrackingError for a non-positive rate or duration, negative noise or horizon,
// or a duration too short for three samples.
PredictionScore score_prediction(const HeadPath& path, const pools::ProjectorElement& projector, Prediction method,
                                 const PredictionScoreSpec& spec);

}  // namespace aquapool::tracking
