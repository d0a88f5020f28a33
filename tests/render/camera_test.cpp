#include "render/camera.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <string>

#include "render/error.hpp"

namespace aquapool::render {
namespace {

// A screen 2w × 2h in the plane z = 0, centred on the origin, facing +z.
pools::ProjectorElement centred_screen(float w, float h, float eye_x, float eye_y, float distance, float near_plane) {
  pools::ProjectorElement p;
  p.eye = {eye_x, eye_y, distance};
  p.lower_left = {-w, -h, 0};
  p.lower_right = {w, -h, 0};
  p.upper_left = {-w, h, 0};
  p.near_plane = near_plane;
  p.far_plane = 50;
  return p;
}

Eigen::Vector3d transform(const Eigen::Matrix4d& m, const pools::Vec3& p) {
  const Eigen::Vector4d r = m * Eigen::Vector4d(p[0], p[1], p[2], 1);
  return r.head<3>() / r.w();
}

constexpr double kTight = 1e-6;  // all inputs are exact in float; errors come from float→double only

const struct {
  float w, h, eye_x, eye_y, distance, near_plane;
} kWindows[] = {
    {1.0f, 0.75f, 0, 0, 2, 0.1f},           // centred: symmetric frustum
    {0.8f, 0.6f, 0, 0, 0.5f, 0.25f},
    {1.0f, 0.75f, 0.5f, 0, 2, 0.1f},        // eye right of centre
    {1.0f, 0.75f, -0.25f, 0.5f, 1, 0.05f},  // eye up and left
    {2.0f, 1.0f, 3.0f, -2.0f, 4, 1.0f},     // eye outside the window's extent
};

TEST(CameraTest, FrustumMatchesTheClosedForm) {
  for (const auto& d : kWindows) {
    SCOPED_TRACE("eye (" + std::to_string(d.eye_x) + ", " + std::to_string(d.eye_y) + ", " + std::to_string(d.distance) + ")");
    const Camera c = make_camera(centred_screen(d.w, d.h, d.eye_x, d.eye_y, d.distance, d.near_plane), pools::Eye::Mono);
    const double n = d.near_plane, dist = d.distance;
    EXPECT_NEAR(c.frustum.left, n * (-d.w - d.eye_x) / dist, kTight);
    EXPECT_NEAR(c.frustum.right, n * (d.w - d.eye_x) / dist, kTight);
    EXPECT_NEAR(c.frustum.bottom, n * (-d.h - d.eye_y) / dist, kTight);
    EXPECT_NEAR(c.frustum.top, n * (d.h - d.eye_y) / dist, kTight);
    EXPECT_DOUBLE_EQ(c.frustum.near_plane, n);
    EXPECT_DOUBLE_EQ(c.frustum.far_plane, 50);
  }
}

TEST(CameraTest, CentredEyeGivesASymmetricFrustum) {
  const Camera c = make_camera(centred_screen(1.0f, 0.75f, 0, 0, 2, 0.1f), pools::Eye::Mono);
  EXPECT_DOUBLE_EQ(c.frustum.left, -c.frustum.right);
  EXPECT_DOUBLE_EQ(c.frustum.bottom, -c.frustum.top);
  EXPECT_NEAR(c.frustum.right, 0.1 * 1.0 / 2, kTight);
  EXPECT_NEAR(c.frustum.top, 0.1 * 0.75 / 2, kTight);
}

TEST(CameraTest, ScreenCornersProjectToTheCornersOfTheViewport) {
  for (const auto& d : kWindows) {
    const pools::ProjectorElement p = centred_screen(d.w, d.h, d.eye_x, d.eye_y, d.distance, d.near_plane);
    const Camera c = make_camera(p, pools::Eye::Mono);
    const Eigen::Matrix4d mvp = c.projection * c.view;
    EXPECT_TRUE(transform(mvp, p.lower_left).head<2>().isApprox(Eigen::Vector2d(-1, -1), kTight));
    EXPECT_TRUE(transform(mvp, p.lower_right).head<2>().isApprox(Eigen::Vector2d(1, -1), kTight));
    EXPECT_TRUE(transform(mvp, p.upper_left).head<2>().isApprox(Eigen::Vector2d(-1, 1), kTight));
  }
}

TEST(CameraTest, ViewMovesTheEyeToTheOriginAndTheScreenToMinusDistance) {
  // A wall screen in the plane x = -2, facing +x (towards the eye); corners in
  // world units so that vr = -z, vu = +y, vn = +x.
  pools::ProjectorElement p;
  p.lower_left = {-2, 0, 1};
  p.lower_right = {-2, 0, -1};
  p.upper_left = {-2, 1.5f, 1};
  p.eye = {1, 0.5f, 0.25f};
  const Camera c = make_camera(p, pools::Eye::Mono);
  EXPECT_TRUE(c.screen_right.isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE(c.screen_up.isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(c.screen_normal.isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(transform(c.view, p.eye).isZero(kTight));
  // Eye-space coordinates: x along vr, y along vu, the screen plane at z = -3.
  EXPECT_TRUE(transform(c.view, p.lower_left).isApprox(Eigen::Vector3d(-0.75, -0.5, -3), kTight));
  EXPECT_TRUE(transform(c.view, p.lower_right).isApprox(Eigen::Vector3d(1.25, -0.5, -3), kTight));
  EXPECT_TRUE(transform(c.view, p.upper_left).isApprox(Eigen::Vector3d(-0.75, 1.0, -3), kTight));
}

TEST(CameraTest, StereoEyesDifferByTheSeparationAlongScreenRight) {
  pools::ProjectorElement p;
  p.lower_left = {-2, 0, 1};
  p.lower_right = {-2, 0, -1};
  p.upper_left = {-2, 1.5f, 1};
  p.eye = {1, 0.5f, 0.25f};
  p.eye_separation = 0.065f;
  const Camera left = make_camera(p, pools::Eye::Left);
  const Camera mono = make_camera(p, pools::Eye::Mono);
  const Camera right = make_camera(p, pools::Eye::Right);
  const double sep = static_cast<double>(0.065f);
  EXPECT_TRUE((right.eye - left.eye).isApprox(sep * left.screen_right, kTight));
  EXPECT_TRUE((mono.eye - left.eye).isApprox(sep / 2 * left.screen_right, kTight));
  EXPECT_NEAR((right.eye - left.eye).norm(), sep, kTight);
  // Both frusta shift by the eye offset scaled to the near plane (distance 3).
  EXPECT_NEAR(left.frustum.left - right.frustum.left, p.near_plane * sep / 3, kTight);
  EXPECT_DOUBLE_EQ(left.frustum.top, right.frustum.top);
}

TEST(CameraTest, CornersOffPerpendicularWithinToleranceAreSquared) {
  pools::ProjectorElement p = centred_screen(1, 1, 0, 0, 2, 0.1f);
  p.upper_left[0] += 1e-4f;  // |cos| ≈ 5e-5, inside kMaxCornerCosine
  const Camera c = make_camera(p, pools::Eye::Mono);
  EXPECT_NEAR(c.screen_right.dot(c.screen_up), 0.0, 1e-12);
  const Eigen::Matrix3d rotation = c.view.topLeftCorner<3, 3>();
  EXPECT_NEAR(rotation.determinant(), 1.0, 1e-12);
}

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

const struct {
  const char* name;
  void (*spoil)(pools::ProjectorElement&);
  pools::Eye eye;
  const char* message;
} kRejected[] = {
    {"eye_in_plane", [](pools::ProjectorElement& p) { p.eye = {0.3f, 0.2f, 0}; }, pools::Eye::Mono,
     "lies in the screen plane"},
    {"eye_behind", [](pools::ProjectorElement& p) { p.eye = {0, 0, -1}; }, pools::Eye::Mono, "is behind the screen"},
    {"zero_width", [](pools::ProjectorElement& p) { p.lower_right = p.lower_left; }, pools::Eye::Mono,
     "screen has zero area"},
    {"zero_height", [](pools::ProjectorElement& p) { p.upper_left = p.lower_left; }, pools::Eye::Mono,
     "screen has zero area"},
    {"collinear", [](pools::ProjectorElement& p) { p.upper_left = {-3, -1, 0}; }, pools::Eye::Mono,
     "screen corners are collinear"},
    {"sheared", [](pools::ProjectorElement& p) { p.upper_left = {-0.9f, 1, 0}; }, pools::Eye::Mono,
     "are not perpendicular"},
    {"near_zero", [](pools::ProjectorElement& p) { p.near_plane = 0; }, pools::Eye::Mono, "near_plane must be > 0"},
    {"near_negative", [](pools::ProjectorElement& p) { p.near_plane = -1; }, pools::Eye::Mono,
     "near_plane must be > 0"},
    {"near_equals_far", [](pools::ProjectorElement& p) { p.far_plane = p.near_plane; }, pools::Eye::Mono,
     "near_plane must be < far_plane"},
    {"near_beyond_far", [](pools::ProjectorElement& p) { p.near_plane = 60; }, pools::Eye::Mono,
     "near_plane must be < far_plane"},
    {"nan_eye", [](pools::ProjectorElement& p) { p.eye[1] = kNaN; }, pools::Eye::Mono, "eye is not finite"},
    {"inf_corner", [](pools::ProjectorElement& p) { p.lower_right[0] = kInf; }, pools::Eye::Mono,
     "lower_right is not finite"},
    {"nan_far", [](pools::ProjectorElement& p) { p.far_plane = kNaN; }, pools::Eye::Mono, "far_plane is not finite"},
    {"nan_separation", [](pools::ProjectorElement& p) { p.eye_separation = kNaN; }, pools::Eye::Left,
     "eye_separation is not finite"},
    {"negative_separation", [](pools::ProjectorElement& p) { p.eye_separation = -0.1f; }, pools::Eye::Left,
     "eye_separation must be ≥ 0"},
    // Stereo offsets move along vr, parallel to the screen: they keep an eye in the plane.
    {"stereo_eye_in_plane", [](pools::ProjectorElement& p) { p.eye = {5, 0, 0}; }, pools::Eye::Right,
     "lies in the screen plane"},
};

TEST(CameraTest, RejectsProjectorsThatGiveNoCamera) {
  for (const auto& d : kRejected) {
    SCOPED_TRACE(d.name);
    pools::ProjectorElement p = centred_screen(1, 1, 0, 0, 2, 0.1f);
    d.spoil(p);
    try {
      make_camera(p, d.eye);
      ADD_FAILURE() << "accepted";
    } catch (const CameraError& e) {
      EXPECT_NE(std::string(e.what()).find(d.message), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("make_camera: ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace aquapool::render
