// The reference of the prediction rows (aquapool-bench tracking and accuracy) on a
// constant-velocity head path, where the answers are closed forms: velocity and
// acceleration prediction are exact, none lags by speed × horizon; and the spec's
// fields refused by name.

#include "tracking/prediction_score.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace aquapool::tracking {
namespace {

const Eigen::Vector3d kVelocity(0.6, -0.2, 0.3);  // m/s

Pose constant_velocity(double t) {
  Pose p;
  p.position = Eigen::Vector3d(0.1, 1.7, -0.4) + kVelocity * t;
  p.orientation = Eigen::AngleAxisd(0.8 * t, Eigen::Vector3d::UnitY());
  return p;
}

pools::ProjectorElement eyes_at_the_sensor() { return {}; }

double largest(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double smallest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

TEST(PredictionScoreTest, VelocityAndAccelerationAreExactOnAConstantVelocityPath) {
  for (auto method : {Prediction::ConstantVelocity, Prediction::ConstantAcceleration}) {
    const auto score = score_prediction(constant_velocity, eyes_at_the_sensor(), method,
                                        {.rate_hz = 60, .seconds = 2, .horizon_ms = 50});
    ASSERT_EQ(score.errors_mm.size(), 120u - 2);
    EXPECT_LT(largest(score.errors_mm), 1e-6) << prediction_name(method);
  }
}

TEST(PredictionScoreTest, NoneLagsBySpeedTimesHorizon) {
  for (double horizon_ms : {0.0, 20.0, 100.0}) {
    const auto score = score_prediction(constant_velocity, eyes_at_the_sensor(), Prediction::None,
                                        {.rate_hz = 60, .seconds = 2, .horizon_ms = horizon_ms});
    const double expected_mm = kVelocity.norm() * horizon_ms;  // m/s × ms = mm
    EXPECT_NEAR(smallest(score.errors_mm), expected_mm, 1e-6) << horizon_ms;
    EXPECT_NEAR(largest(score.errors_mm), expected_mm, 1e-6) << horizon_ms;
  }
}

TEST(PredictionScoreTest, VelocityStaysExactForEyesAwayFromTheSensor) {
  // The head turns at a constant 0.8 rad/s, so eyes 10 cm in front of the sensor move on
  // a helix; velocity prediction turns the head at its angular velocity and stays exact.
  pools::ProjectorElement projector;
  projector.head_to_eye = {0, 0, -0.1f};
  const auto score = score_prediction(constant_velocity, projector, Prediction::ConstantVelocity,
                                      {.rate_hz = 60, .seconds = 2, .horizon_ms = 50});
  EXPECT_LT(largest(score.errors_mm), 1e-6);
}

TEST(PredictionScoreTest, NoiseIsSeededAndCostsVelocityItsExactness) {
  const PredictionScoreSpec spec{.rate_hz = 60, .noise_mm = 0.5, .seed = 7, .seconds = 2, .horizon_ms = 50};
  const auto a = score_prediction(constant_velocity, eyes_at_the_sensor(), Prediction::ConstantVelocity, spec);
  const auto b = score_prediction(constant_velocity, eyes_at_the_sensor(), Prediction::ConstantVelocity, spec);
  EXPECT_EQ(a.errors_mm, b.errors_mm);
  EXPECT_GT(largest(a.errors_mm), 0.5);
}

TEST(PredictionScoreTest, RefusesABadSpecNamingTheField) {
  struct Case {
    PredictionScoreSpec spec;
    std::string field;
  };
  const Case cases[] = {
      {{.rate_hz = 0}, "rate_hz"},
      {{.rate_hz = NAN}, "rate_hz"},
      {{.seconds = -1}, "seconds"},
      {{.noise_mm = -0.1}, "noise_mm"},
      {{.horizon_ms = -5}, "horizon_ms"},
      {{.horizon_ms = INFINITY}, "horizon_ms"},
      {{.cost_passes = 0}, "cost_passes"},
      {{.rate_hz = 1, .seconds = 2}, "three samples"},
  };
  for (const auto& c : cases) {
    try {
      score_prediction(constant_velocity, eyes_at_the_sensor(), Prediction::None, c.spec);
      ADD_FAILURE() << c.field << ": accepted";
    } catch (const TrackingError& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aquapool::tracking
