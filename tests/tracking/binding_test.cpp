#include <gtest/gtest.h>

#include <numbers>

#include "render/view.hpp"
#include "tracking/binding.hpp"

namespace aquapool::tracking {
namespace {

pools::ProjectorElement screen_ahead(std::int32_t sensor) {
  pools::ProjectorElement p;  // a 2×2 screen at z = −1, eye at the origin
  p.eye = {0, 0, 1};
  p.sensor = sensor;
  p.head_to_eye = {0, -0.1f, -0.05f};
  p.eye_separation = 0.064f;
  return p;
}

Pose head_at(double x, double y, double z, double yaw_rad = 0) {
  Pose pose;
  pose.position = {x, y, z};
  pose.orientation = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitY());
  return pose;
}

void expect_eye(const pools::Vec3& eye, double x, double y, double z) {
  EXPECT_NEAR(eye[0], x, 1e-6);
  EXPECT_NEAR(eye[1], y, 1e-6);
  EXPECT_NEAR(eye[2], z, 1e-6);
}

TEST(BindingTest, ASensorMovesTheEyeOfTheProjectorBoundToItAndOfNoOther) {
  const std::vector<pools::ProjectorElement> projectors{screen_ahead(0), screen_ahead(1), screen_ahead(-1)};
  auto pipe = render::single_channel_pipe(64, 64);
  std::vector<std::optional<Pose>> poses{head_at(0.3, 1.0, 2.0), std::nullopt};

  const auto view = bind_eyes(pipe, projectors, poses);
  // Bound, with a pose: the sensor's position plus the head-to-eye offset.
  expect_eye(view.projectors[0].eye, 0.3, 0.9, 1.95);
  // Bound to a sensor that has no pose yet, and unbound: exactly as configured.
  EXPECT_EQ(view.projectors[1].eye, projectors[1].eye);
  EXPECT_EQ(view.projectors[2].eye, projectors[2].eye);
  EXPECT_EQ(view.projectors[2].sensor, -1);
}

TEST(BindingTest, AnUnboundDisplayIsDrawnExactlyAsConfigured) {
  const std::vector<pools::ProjectorElement> projectors{screen_ahead(-1)};
  const auto pipe = render::side_by_side_stereo_pipe(128, 64);
  std::vector<std::optional<Pose>> poses{head_at(5, 5, 5)};
  const auto view = bind_eyes(pipe, projectors, poses);
  ASSERT_EQ(view.projectors.size(), 1u);
  EXPECT_EQ(view.pipe.channels[0].eye, pools::Eye::Left);
  EXPECT_EQ(view.pipe.channels[1].eye, pools::Eye::Right);
  EXPECT_EQ(view.projectors[0].eye, projectors[0].eye);
}

TEST(BindingTest, StereoEyesFollowTheHeadsOrientationNotTheScreen) {
  const std::vector<pools::ProjectorElement> projectors{screen_ahead(0)};
  const auto pipe = render::side_by_side_stereo_pipe(128, 64);
  // Turned 90° to the left (yaw +90°): the head faces world −x and its right (+x) points to −z.
  std::vector<std::optional<Pose>> poses{head_at(0, 0, 2, std::numbers::pi / 2)};
  const auto view = bind_eyes(pipe, projectors, poses);
  ASSERT_EQ(view.projectors.size(), 3u);
  const auto& left = view.projectors[view.pipe.channels[0].projector];
  const auto& right = view.projectors[view.pipe.channels[1].projector];
  EXPECT_EQ(view.pipe.channels[0].eye, pools::Eye::Mono);
  EXPECT_EQ(view.pipe.channels[1].eye, pools::Eye::Mono);
  // Midpoint: head_to_eye (0, −0.1, −0.05) turned: forward −z becomes −x.
  expect_eye(view.projectors[0].eye, -0.05, -0.1, 2);
  expect_eye(left.eye, -0.05, -0.1, 2 + 0.032);
  expect_eye(right.eye, -0.05, -0.1, 2 - 0.032);
  EXPECT_EQ(left.lower_left, projectors[0].lower_left);
}

TEST(BindingTest, AProjectorNamingASensorBeyondThePoolStaysAsConfigured) {
  const std::vector<pools::ProjectorElement> projectors{screen_ahead(7)};
  const auto pipe = render::single_channel_pipe(64, 64);
  std::vector<std::optional<Pose>> poses{head_at(1, 1, 1)};
  const auto view = bind_eyes(pipe, projectors, poses);
  EXPECT_EQ(view.projectors.size(), 1u);
  EXPECT_EQ(view.projectors[0].eye, projectors[0].eye);
}

}  // namespace
}  // namespace aquapool::tracking
