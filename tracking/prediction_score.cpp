#include "tracking/prediction_score.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <string>

namespace aquapool::tracking {

namespace {

void check(bool ok, const std::string& what) {
  if (!ok) throw TrackingError("prediction score: " + what);
}

}  // namespace

PredictionScore score_prediction(const HeadPath& path, const pools::ProjectorElement& projector, Prediction method,
                                 const PredictionScoreSpec& spec) {
  check(std::isfinite(spec.rate_hz) && spec.rate_hz > 0, "rate_hz must be positive");
  check(std::isfinite(spec.seconds) && spec.seconds > 0, "seconds must be positive");
  check(std::isfinite(spec.noise_mm) && spec.noise_mm >= 0, "noise_mm must not be negative");
  check(std::isfinite(spec.horizon_ms) && spec.horizon_ms >= 0, "horizon_ms must not be negative");
  check(spec.cost_passes >= 1, "cost_passes must be at least 1");
  const auto count = static_cast<std::size_t>(spec.seconds * spec.rate_hz);
  check(count >= 3, "seconds × rate_hz must give at least three samples");

  std::mt19937_64 random(spec.seed);
  std::normal_distribution<double> noise(0, spec.noise_mm / 1000);
  const double period = 1 / spec.rate_hz;
  std::vector<TimedPose> samples(count);
  for (std::size_t k = 0; k < count; ++k) {
    samples[k].time_ns = std::llround(static_cast<double>(k) * period * 1e9);
    // The pose at the stamp itself, not at k × period: the stamp is rounded to 1 ns, and
    // extrapolation would carry that mismatch into the error.
    samples[k].pose = path(static_cast<double>(samples[k].time_ns) * 1e-9);
    if (spec.noise_mm > 0) samples[k].pose.position += Eigen::Vector3d(noise(random), noise(random), noise(random));
  }
  const auto horizon_ns = std::llround(spec.horizon_ms * 1e6);

  // The timed loop does only what a node does per head and frame: predict, place the
  // eyes. The median of several passes, because the machine may be shared.
  std::vector<Eigen::Vector3d> predicted(count);
  std::vector<double> pass_ns;
  for (int pass = 0; pass < spec.cost_passes; ++pass) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 2; k < count; ++k) {
      const auto pose = predict(std::span(samples).subspan(k - 2, 3), samples[k].time_ns + horizon_ns, method);
      predicted[k] = eyes_of(pose, projector.head_to_eye, projector.eye_separation).centre;
    }
    pass_ns.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(pass_ns.begin(), pass_ns.begin() + static_cast<std::ptrdiff_t>(pass_ns.size() / 2), pass_ns.end());

  PredictionScore score;
  score.cost_ns = pass_ns[pass_ns.size() / 2] / static_cast<double>(count - 2);
  score.errors_mm.reserve(count - 2);
  for (std::size_t k = 2; k < count; ++k) {
    const double t = static_cast<double>(samples[k].time_ns + horizon_ns) * 1e-9;
    const auto truth = eyes_of(path(t), projector.head_to_eye, projector.eye_separation).centre;
    score.errors_mm.push_back((predicted[k] - truth).norm() * 1000);
  }
  return score;
}

}  // namespace aquapool::tracking
