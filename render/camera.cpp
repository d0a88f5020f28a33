#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <string>

#include "render/error.hpp"

namespace aquapool::render {

namespace {

Eigen::Vector3d to_vector(const pools::Vec3& v) {
  return {static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2])};
}

std::string show(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']';
  return out.str();
}

[[noreturn]] void fail(const std::string& problem) {
  throw CameraError("make_camera: " + problem);
}

void check_finite(const pools::Vec3& v, const char* field) {
  for (const float c : v) {
    if (!std::isfinite(c)) {
      fail(std::string(field) + " is not finite: " + show(to_vector(v)));
    }
  }
}

void check_finite(float value, const char* field) {
  if (!std::isfinite(value)) {
    fail(std::string(field) + " is not finite: " + std::to_string(value));
  }
}

void validate_scalars(const pools::ProjectorElement& p) {
  check_finite(p.eye, "eye");
  check_finite(p.lower_left, "lower_left");
  check_finite(p.lower_right, "lower_right");
  check_finite(p.upper_left, "upper_left");
  check_finite(p.near_plane, "near_plane");
  check_finite(p.far_plane, "far_plane");
  check_finite(p.eye_separation, "eye_separation");
  if (p.near_plane <= 0) {
    fail("near_plane must be > 0, got " + std::to_string(p.near_plane));
  }
  if (p.near_plane >= p.far_plane) {
    fail("near_plane must be < far_plane, got near " + std::to_string(p.near_plane) + ", far " +
         std::to_string(p.far_plane));
  }
  if (p.eye_separation < 0) {
    fail("eye_separation must be ≥ 0, got " + std::to_string(p.eye_separation));
  }
}

double eye_offset(pools::Eye eye, double separation) {
  switch (eye) {
    case pools::Eye::Mono: return 0.0;
    case pools::Eye::Left: return -separation / 2;
    case pools::Eye::Right: return separation / 2;
  }
  fail("unknown eye value " + std::to_string(static_cast<int>(eye)));
}

}  // namespace

Eigen::Matrix4d frustum_matrix(const Frustum& f) {
  const double l = f.left, r = f.right, b = f.bottom, t = f.top, n = f.near_plane, fa = f.far_plane;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2 * n / (r - l);
  m(0, 2) = (r + l) / (r - l);
  m(1, 1) = 2 * n / (t - b);
  m(1, 2) = (t + b) / (t - b);
  m(2, 2) = -(fa + n) / (fa - n);
  m(2, 3) = -2 * fa * n / (fa - n);
  m(3, 2) = -1;
  return m;
}

Camera make_camera(const pools::ProjectorElement& projector, pools::Eye eye) {
  validate_scalars(projector);
  const Eigen::Vector3d pa = to_vector(projector.lower_left);
  const Eigen::Vector3d pb = to_vector(projector.lower_right);
  const Eigen::Vector3d pc = to_vector(projector.upper_left);

  const Eigen::Vector3d across = pb - pa;
  const Eigen::Vector3d upward = pc - pa;
  if (across.norm() <= kMinScreenEdge || upward.norm() <= kMinScreenEdge) {
    fail("screen has zero area: lower_left " + show(pa) + ", lower_right " + show(pb) + ", upper_left " +
         show(pc));
  }
  const double sine = across.cross(upward).norm() / (across.norm() * upward.norm());
  if (sine <= kCollinearSine) {
    fail("screen corners are collinear: lower_left " + show(pa) + ", lower_right " + show(pb) +
         ", upper_left " + show(pc));
  }
  const double cosine = across.dot(upward) / (across.norm() * upward.norm());
  if (std::abs(cosine) > kMaxCornerCosine) {
    fail("screen edges lower_left→lower_right and lower_left→upper_left are not perpendicular (cos " +
         std::to_string(cosine) + ", tolerance " + std::to_string(kMaxCornerCosine) + ")");
  }

  Camera camera;
  camera.screen_right = across.normalized();
  // Within the tolerance, make vu exactly perpendicular so the view is a pure rotation.
  camera.screen_up = (upward - upward.dot(camera.screen_right) * camera.screen_right).normalized();
  camera.screen_normal = camera.screen_right.cross(camera.screen_up);

  camera.eye = to_vector(projector.eye) +
               eye_offset(eye, static_cast<double>(projector.eye_separation)) * camera.screen_right;

  const Eigen::Vector3d va = pa - camera.eye;
  const Eigen::Vector3d vb = pb - camera.eye;
  const Eigen::Vector3d vc = pc - camera.eye;
  const double distance = -camera.screen_normal.dot(va);
  if (std::abs(distance) <= kMinEyeToScreenPlane) {
    fail("eye " + show(camera.eye) + " lies in the screen plane (distance " + std::to_string(distance) + ")");
  }
  if (distance < 0) {
    fail("eye " + show(camera.eye) + " is behind the screen (the front is (lower_right − lower_left) × " +
         "(upper_left − lower_left)); distance " + std::to_string(distance));
  }

  const double n = static_cast<double>(projector.near_plane);
  const double scale = n / distance;
  camera.frustum = Frustum{
      .left = camera.screen_right.dot(va) * scale,
      .right = camera.screen_right.dot(vb) * scale,
      .bottom = camera.screen_up.dot(va) * scale,
      .top = camera.screen_up.dot(vc) * scale,
      .near_plane = n,
      .far_plane = static_cast<double>(projector.far_plane),
  };
  camera.projection = frustum_matrix(camera.frustum);

  Eigen::Matrix4d rotation = Eigen::Matrix4d::Identity();
  rotation.block<1, 3>(0, 0) = camera.screen_right.transpose();
  rotation.block<1, 3>(1, 0) = camera.screen_up.transpose();
  rotation.block<1, 3>(2, 0) = camera.screen_normal.transpose();
  Eigen::Matrix4d translation = Eigen::Matrix4d::Identity();
  translation.block<3, 1>(0, 3) = -camera.eye;
  camera.view = rotation * translation;
  return camera;
}

}  // namespace aquapool::render
