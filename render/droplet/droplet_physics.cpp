#include "render/droplet/droplet_physics.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "render/error.hpp"

namespace aquapool::render::droplet {

namespace {

// Below this fraction of |f_ext| a direction is taken as absent (T on a horizontal
// plane, dp under a bump normal along gravity): normalising it would amplify rounding.
constexpr double kDirectionFloor = 1e-12;

void require(bool ok, const std::string& prefix, const char* field, const std::string& rule) {
  if (!ok) throw SceneError(prefix + "." + field + ": " + rule);
}

std::string got(double v) { return ", got " + std::to_string(v); }

}  // namespace

PlaneFrame PlaneFrame::tilted(const Eigen::Vector3d& center, Eigen::Vector2d size_m, double tilt_deg) {
  const double a = tilt_deg * std::numbers::pi / 180.0;
  PlaneFrame f;
  f.right = Eigen::Vector3d(1, 0, 0);
  f.up = Eigen::Vector3d(0, std::sin(a), -std::cos(a));
  f.normal = f.right.cross(f.up);
  f.size_m = size_m;
  f.origin = center - 0.5 * size_m.x() * f.right - 0.5 * size_m.y() * f.up;
  return f;
}

Eigen::Vector2d PlaneFrame::coordinates(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - origin;
  return {d.dot(right) / size_m.x(), d.dot(up) / size_m.y()};
}

void DropletPhysics::validate(const std::string& prefix) const {
  require(std::isfinite(mass_kg) && mass_kg > 0, prefix, "mass", "must be a finite number > 0 (kg)" + got(mass_kg));
  require(std::isfinite(affinity) && affinity > 0, prefix, "affinity",
          "must be a finite number > 0 (the resistance α of eq. 1)" + got(affinity));
  require(gravity.allFinite() && gravity.norm() > 0, prefix, "gravity", "must be a finite, non-zero vector");
  require(std::isfinite(max_speed) && max_speed > 0, prefix, "max_speed", "must be a finite number > 0 (m/s)" + got(max_speed));
  require(std::isfinite(bumpy_speed) && bumpy_speed > 0, prefix, "bumpy_speed",
          "must be a finite number > 0 (m/s)" + got(bumpy_speed));
  require(std::isfinite(bumpy_epsilon) && bumpy_epsilon >= 0 && bumpy_epsilon <= 2, prefix, "bumpy_epsilon",
          "must be in [0, 2] (N·N' lies in [-1, 1])" + got(bumpy_epsilon));
  require(std::isfinite(tick_seconds) && tick_seconds > 0, prefix, "tick_seconds",
          "must be a finite number > 0" + got(tick_seconds));
  require(sub_steps >= 1 && sub_steps <= 64, prefix, "sub_steps", "must be in [1, 64]" + got(sub_steps));
  require(footprint >= 1 && footprint <= 64, prefix, "footprint", "must be in [1, 64]" + got(footprint));
  require(std::isfinite(radius_m) && radius_m > 0, prefix, "radius", "must be a finite number > 0 (m)" + got(radius_m));
}

StepResult step_with_normal(Droplet& droplet, const Eigen::Vector3d& n, const PlaneFrame& plane,
                            const DropletPhysics& physics, double dt) {
  const Eigen::Vector3d& n_plane = plane.normal;
  const Eigen::Vector3d f_ext = physics.mass_kg * physics.gravity;
  const double floor = kDirectionFloor * f_ext.norm();

  StepResult result;
  const Eigen::Vector3d dp = f_ext - n.dot(f_ext) * n;  // eq. 2
  const double dp_length = dp.norm();
  if (dp_length > floor) {
    const Eigen::Vector3d direction = dp / dp_length;
    const Eigen::Vector3d f_int = -physics.affinity * dp;                        // eq. 1
    const double drive = std::max(0.0, (f_ext + f_int).dot(direction));          // eq. 5
    result.acceleration = drive / physics.mass_kg * direction;
  }
  Eigen::Vector3d v = droplet.velocity + result.acceleration * dt;  // eq. 6

  // eq. 3, 4, 7: T and B span the plane. On a horizontal plane T is undefined, and any
  // orthonormal pair of the plane gives the same projection: take its edges.
  Eigen::Vector3d t = f_ext - n_plane.dot(f_ext) * n_plane;
  t = t.norm() > floor ? Eigen::Vector3d(t.normalized()) : plane.up;
  const Eigen::Vector3d b = t.cross(n_plane);
  Eigen::Vector3d vp = t * t.dot(v) + b * b.dot(v);

  result.bumpy = n.dot(n_plane) < 1.0 - physics.bumpy_epsilon;  // eq. 9
  const double limit = result.bumpy ? std::min(physics.bumpy_speed, physics.max_speed) : physics.max_speed;
  const double speed = vp.norm();
  if (speed > limit) vp *= limit / speed;

  droplet.velocity = vp;
  droplet.position += vp * dt;  // eq. 8
  return result;
}

void step_tick(Droplet& droplet, const BumpMap& bumps, const PlaneFrame& plane, const DropletPhysics& physics) {
  const double dt = physics.tick_seconds / physics.sub_steps;
  for (std::uint32_t i = 0; i < physics.sub_steps; ++i) {
    const Eigen::Vector2d st = plane.coordinates(droplet.position);
    const Eigen::Vector3d n =
        plane.to_world(bumps.footprint_normal(st.x(), st.y(), physics.radius_m, physics.footprint));
    step_with_normal(droplet, n, plane, physics, dt);
  }
}

}  // namespace aquapool::render::droplet
