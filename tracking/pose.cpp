#include "tracking/pose.hpp"

#include <cmath>
#include <string>

namespace aquapool::tracking {
namespace {

bool finite(std::span<const float> values) {
  for (float v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

Pose validated_pose(const pools::Vec3& position, const std::array<float, 4>& q) {
  if (!finite(position)) throw TrackingError("sensor position is not finite (NaN or infinity)");
  if (!finite(q)) throw TrackingError("sensor orientation is not finite (NaN or infinity)");
  Pose pose;
  pose.position = Eigen::Vector3d(position[0], position[1], position[2]);
  pose.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
  const double norm = pose.orientation.norm();
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    throw TrackingError("sensor orientation has length " + std::to_string(norm) + ", not within " +
                        std::to_string(kQuaternionNormTolerance) + " of 1: not a rotation");
  }
  pose.orientation.normalize();
  return pose;
}

Pose validated_pose(const pools::SensorElement& sensor) { return validated_pose(sensor.position, sensor.orientation); }

Eyes eyes_of(const Pose& head, const pools::Vec3& head_to_eye, float eye_separation) {
  const Eigen::Matrix3d rotation = head.orientation.toRotationMatrix();
  const Eigen::Vector3d offset(head_to_eye[0], head_to_eye[1], head_to_eye[2]);
  Eyes eyes;
  eyes.centre = head.position + rotation * offset;
  const Eigen::Vector3d half = rotation.col(0) * (static_cast<double>(eye_separation) / 2);
  eyes.left = eyes.centre - half;
  eyes.right = eyes.centre + half;
  return eyes;
}

}  // namespace aquapool::tracking
