#include <gtest/gtest.h>

#include "tracking/prediction.hpp"

namespace aquapool::tracking {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// Samples of a path p(t) = p0 + v t + a t²/2 turning at ω rad/s about +y, every 10 ms.
std::vector<TimedPose> path(const Eigen::Vector3d& v, const Eigen::Vector3d& a, double omega, int count) {
  std::vector<TimedPose> out;
  for (int i = 0; i < count; ++i) {
    const double t = i * 0.01;
    TimedPose s;
    s.time_ns = i * 10 * kMs;
    s.pose.position = Eigen::Vector3d(1, 2, 3) + v * t + a * (t * t / 2);
    s.pose.orientation = Eigen::AngleAxisd(omega * t, Eigen::Vector3d::UnitY());
    out.push_back(s);
  }
  return out;
}

TEST(PredictionTest, ConstantVelocityIsExactOnAConstantVelocityPath) {
  const Eigen::Vector3d v(0.8, -0.1, 0.3);
  const auto samples = path(v, Eigen::Vector3d::Zero(), 1.5, 4);
  const std::int64_t at = 30 * kMs + 50 * kMs;  // 50 ms past the last sample
  const double t = 0.08;
  for (auto method : {Prediction::ConstantVelocity, Prediction::ConstantAcceleration}) {
    const Pose p = predict(samples, at, method);
    EXPECT_NEAR((p.position - (Eigen::Vector3d(1, 2, 3) + v * t)).norm(), 0, 1e-12) << prediction_name(method);
    const Eigen::Quaterniond truth(Eigen::AngleAxisd(1.5 * t, Eigen::Vector3d::UnitY()));
    EXPECT_NEAR(p.orientation.angularDistance(truth), 0, 1e-9) << prediction_name(method);
  }
}

TEST(PredictionTest, ConstantAccelerationIsExactOnAParabolaWhereVelocityLags) {
  const Eigen::Vector3d v(0.5, 0, 0), a(0, 0, 4);
  const auto samples = path(v, a, 0, 3);
  const double t = 0.02 + 0.05;
  const Eigen::Vector3d truth = Eigen::Vector3d(1, 2, 3) + v * t + a * (t * t / 2);
  EXPECT_NEAR((predict(samples, 70 * kMs, Prediction::ConstantAcceleration).position - truth).norm(), 0, 1e-12);
  EXPECT_GT((predict(samples, 70 * kMs, Prediction::ConstantVelocity).position - truth).norm(), 1e-3);
}

TEST(PredictionTest, NoneHoldsTheNewestSample) {
  const auto samples = path(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero(), 0, 3);
  EXPECT_EQ(predict(samples, 90 * kMs, Prediction::None).position, samples.back().pose.position);
}

TEST(PredictionTest, DegenerateHistoriesFallBackInsteadOfDividingByZero) {
  auto samples = path(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero(), 0, 3);
  // One sample, or two sharing a time stamp: nothing to extrapolate from.
  const std::vector<TimedPose> one{samples.back()};
  EXPECT_EQ(predict(one, 50 * kMs, Prediction::ConstantAcceleration).position, samples.back().pose.position);
  std::vector<TimedPose> same_time{samples[1], samples[2]};
  same_time[0].time_ns = same_time[1].time_ns;
  const Pose p = predict(same_time, 50 * kMs, Prediction::ConstantVelocity);
  EXPECT_TRUE(p.position.allFinite());
  EXPECT_EQ(p.position, samples[2].pose.position);
  // Acceleration with only two usable samples is velocity.
  std::vector<TimedPose> two_usable{samples[0], samples[1], samples[2]};
  two_usable[0].time_ns = two_usable[1].time_ns;
  EXPECT_EQ(predict(two_usable, 50 * kMs, Prediction::ConstantAcceleration).position,
            predict(two_usable, 50 * kMs, Prediction::ConstantVelocity).position);
  EXPECT_THROW(predict(std::vector<TimedPose>{}, 0, Prediction::None), TrackingError);
}

TEST(PredictionTest, AStaleSensorHoldsItsLastPoseInsteadOfDrifting) {
  const auto samples = path(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero(), 2, 3);
  const Pose p = predict(samples, samples.back().time_ns + kMaxPredictionNs + 1, Prediction::ConstantVelocity);
  EXPECT_EQ(p.position, samples.back().pose.position);
  EXPECT_TRUE(p.orientation.isApprox(samples.back().pose.orientation));
}

TEST(PredictionTest, NamesRoundTrip) {
  for (auto p : {Prediction::None, Prediction::ConstantVelocity, Prediction::ConstantAcceleration}) {
    EXPECT_EQ(prediction_from_name(prediction_name(p)), p);
  }
  EXPECT_FALSE(prediction_from_name("kalman"));
}

}  // namespace
}  // namespace aquapool::tracking
