#pragma once
// A tracked head's pose and the eyes it carries. The head frame is OpenGL's: +x to the
// wearer's right, +y up, −z forward; a sensor's orientation turns head-frame vectors
// into world vectors.

#include <stdexcept>

#include <Eigen/Geometry>

#include "pools/elements.hpp"

namespace aquapool::tracking {

class TrackingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// A quaternion within this distance of unit length is normalised (float rounding, a
// bridge's fixed-point encoding); one farther off is not a rotation someone meant and
// is rejected.
inline constexpr double kQuaternionNormTolerance = 0.1;

// The pose a sensor element or a feed sample holds. Throws TrackingError naming the
// field for a non-finite position or orientation, or an orientation whose length is
// more than kQuaternionNormTolerance from 1 (zero included).
Pose validated_pose(const pools::Vec3& position, const std::array<float, 4>& orientation_xyzw);
Pose validated_pose(const pools::SensorElement& sensor);

struct Eyes {
  Eigen::Vector3d left, centre, right;
};

// The eyes of a head at `head`: their midpoint `head_to_eye` away in the head frame,
// each eye half the separation along the head's +x. Stereo follows the head's
// orientation, not the screen's: a user who tilts his head sees the eyes tilt.
Eyes eyes_of(const Pose& head, const pools::Vec3& head_to_eye, float eye_separation);

}  // namespace aquapool::tracking
