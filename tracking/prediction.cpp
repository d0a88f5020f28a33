#include "tracking/prediction.hpp"

#include <array>

namespace aquapool::tracking {
namespace {

constexpr std::array<std::pair<Prediction, std::string_view>, 3> kNames{{
    {Prediction::None, "none"},
    {Prediction::ConstantVelocity, "velocity"},
    {Prediction::ConstantAcceleration, "acceleration"},
}};

double seconds_between(std::int64_t from_ns, std::int64_t to_ns) { return static_cast<double>(to_ns - from_ns) * 1e-9; }

// The rotation from a to b, as a rotation vector (axis × angle), taking the short way.
Eigen::Vector3d rotation_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  Eigen::Quaterniond delta = b * a.conjugate();
  if (delta.w() < 0) delta.coeffs() = -delta.coeffs();
  const Eigen::AngleAxisd angle_axis(delta);
  return angle_axis.axis() * angle_axis.angle();
}

Eigen::Quaterniond turned(const Eigen::Quaterniond& q, const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < 1e-12) return q;
  return (Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle)) * q).normalized();
}

}  // namespace

std::string_view prediction_name(Prediction p) {
  for (const auto& [value, name] : kNames) {
    if (value == p) return name;
  }
  return "unknown";
}

std::optional<Prediction> prediction_from_name(std::string_view name) {
  for (const auto& [value, known] : kNames) {
    if (known == name) return value;
  }
  return std::nullopt;
}

Pose predict(std::span<const TimedPose> samples, std::int64_t at_ns, Prediction method) {
  if (samples.empty()) throw TrackingError("prediction needs at least one sample");
  const TimedPose& last = samples.back();
  if (method == Prediction::None || at_ns <= last.time_ns || at_ns - last.time_ns > kMaxPredictionNs) return last.pose;

  // The usable history: consecutive samples with increasing time stamps.
  std::size_t usable = 1;
  const std::size_t wanted = method == Prediction::ConstantAcceleration ? 3 : 2;
  while (usable < wanted && usable < samples.size() &&
         samples[samples.size() - usable - 1].time_ns < samples[samples.size() - usable].time_ns) {
    ++usable;
  }
  if (usable < 2) return last.pose;

  const TimedPose& prev = samples[samples.size() - 2];
  const double dt = seconds_between(prev.time_ns, last.time_ns);
  const double h = seconds_between(last.time_ns, at_ns);
  Pose out;
  out.orientation = turned(last.pose.orientation, rotation_between(prev.pose.orientation, last.pose.orientation) * (h / dt));
  const Eigen::Vector3d velocity = (last.pose.position - prev.pose.position) / dt;
  out.position = last.pose.position + velocity * h;
  if (usable == 3) {
    // Newton's form of the parabola through the three samples: exact for a path of
    // constant acceleration.
    const TimedPose& first = samples[samples.size() - 3];
    const double dt0 = seconds_between(first.time_ns, prev.time_ns);
    const Eigen::Vector3d earlier_velocity = (prev.pose.position - first.pose.position) / dt0;
    const Eigen::Vector3d second_difference = (velocity - earlier_velocity) / (dt0 + dt);
    out.position += second_difference * (h * (h + dt));
  }
  return out;
}

}  // namespace aquapool::tracking
