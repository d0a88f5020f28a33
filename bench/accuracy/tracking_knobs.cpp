#include "bench/accuracy/tracking_knobs.hpp"

#include <chrono>
#include <string>

#include "bench/harness/stats.hpp"
#include "bench/harness/table.hpp"
#include "bench/latency/tracking_bench.hpp"
#include "node/render_node.hpp"
#include "tracking/prediction_score.hpp"
#include "tracking/synthetic_walk.hpp"
#include "tracking/tracking_config.hpp"

namespace aquapool::bench::accuracy {

namespace {

constexpr int kCostPasses = 5;

}  // namespace

std::vector<AccuracyRow> tracking_rows(const TrackingKnobOptions& o) {
  const auto config = tracking::load_tracking_config(o.config);
  const auto projector = latency::first_bound_projector(o.config);
  const tracking::SyntheticWalk walk(config.users.at(0));
  // What aquapool-node runs with unless told (--prediction), and the horizon it then
  // lags by in locked mode, the one mode whose latency is fixed: its budget D.
  const node::NodeOptions node_defaults;
  const tracking::Prediction node_prediction = node_defaults.tracking.prediction;
  const double locked_budget_ms = std::chrono::duration<double, std::milli>(node_defaults.latency_budget).count();
  const std::string reference =
      "the true path of the AQUA room's first synthetic walker, sampled at " + harness::fixed(config.rate_hz, 0) +
      " Hz with " + harness::fixed(o.noise_mm, 1) + " mm noise, " + harness::fixed(o.walk_seconds, 0) +
      " s (error: median eye-midpoint distance at the horizon); time: one prediction with its eyes, median of " +
      std::to_string(kCostPasses) + " passes; the horizon is the motion-to-photon latency (locked: its budget, " +
      harness::fixed(locked_budget_ms, 0) + " ms; free and barrier: about a frame)";
  std::vector<AccuracyRow> rows;
  for (auto method : {tracking::Prediction::None, tracking::Prediction::ConstantVelocity,
                      tracking::Prediction::ConstantAcceleration}) {
    const std::string name(tracking::prediction_name(method));
    for (double horizon : o.horizons_ms) {
      const auto score = tracking::score_prediction([&walk](double t) { return walk.at(t); }, projector, method,
                                                    {.rate_hz = config.rate_hz, .noise_mm = o.noise_mm,
                                                     .seed = config.seed, .seconds = o.walk_seconds,
                                                     .horizon_ms = horizon, .cost_passes = kCostPasses});
      // One knob per method, so each method's horizons make one line of the plot.
      rows.push_back({"head-tracking", name + " prediction x horizon", name + " " + harness::fixed(horizon, 0) + " ms",
                      score.cost_ns / 1e6, harness::summarize(score.errors_mm).p50, "mm eye error", reference,
                      method == node_prediction && horizon == locked_budget_ms});
    }
  }
  return rows;
}

}  // namespace aquapool::bench::accuracy
