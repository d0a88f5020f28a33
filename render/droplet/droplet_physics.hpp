#pragma once
// One droplet's motion over a bump-mapped plane: the particle model of the droplet
// paper (§3, eq. 1–9). GL-free.
//
//   dp   = f_ext − (N·f_ext) N                        direction of movement (eq. 2)
//   T    = f_ext − (N'·f_ext) N',  B = T × N'          the plane's tangent, binormal (eq. 3, 4)
//   f_int = −α dp                                      resistance (eq. 1)
//   a_p  = max(0, (f_ext + f_int)·d̂) / m · d̂,  d̂ = dp/|dp|          (eq. 5)
//   v   += a_p Δt;  v_p = T(T·v) + B(B·v);  P += v_p Δt              (eq. 6–8)
//   |v_p| ≤ max_speed, and ≤ bumpy_speed where N·N' < 1 − ε          (eq. 9)
//
// Two deliberate departures from the paper's letters, both for stability: a_p is
// projected on the unit direction d̂ (the paper's dp·dp makes a_p grow with |f_ext|³),
// and resistance may stop a droplet but never push it uphill (max(0, ·)), so a huge α
// gives a droplet that stays put rather than one that shoots up the plane. Where
// T vanishes (a horizontal plane) or dp does (a bump normal along gravity), the
// update has no direction and adds no acceleration: no NaN.

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "render/droplet/bump_map.hpp"

namespace aquapool::render::droplet {

// The plane in world coordinates: origin at its lower-left corner, unit `right` and
// `up` along its edges, `normal` N' = right × up (towards the viewer).
struct PlaneFrame {
  Eigen::Vector3d origin{0, 0, 0};
  Eigen::Vector3d right{1, 0, 0};
  Eigen::Vector3d up{0, 1, 0};
  Eigen::Vector3d normal{0, 0, 1};
  Eigen::Vector2d size_m{1, 1};

  // A plane centred at `center`, its bottom edge along world x, tilted by tilt_deg
  // from horizontal (0: floor, normal +y; 90: wall facing +z).
  static PlaneFrame tilted(const Eigen::Vector3d& center, Eigen::Vector2d size_m, double tilt_deg);
  // The world point of plane coordinates (s, t) in [0, 1]².
  Eigen::Vector3d point(double s, double t) const { return origin + s * size_m.x() * right + t * size_m.y() * up; }
  // Plane coordinates of a world point (its projection onto the plane).
  Eigen::Vector2d coordinates(const Eigen::Vector3d& p) const;
  // A plane-frame bump normal in world coordinates.
  Eigen::Vector3d to_world(const Eigen::Vector3d& n) const { return n.x() * right + n.y() * up + n.z() * normal; }
};

struct DropletPhysics {
  double mass_kg = 0.001;
  double affinity = 0.9;                 // α, dimensionless, > 0; ≥ 1 keeps droplets from starting
  Eigen::Vector3d gravity{0, -9.81, 0};  // m/s², world
  double max_speed = 0.3;                // m/s
  double bumpy_speed = 0.08;             // m/s where N·N' < 1 − ε
  double bumpy_epsilon = 0.02;           // ε of eq. 9
  double tick_seconds = 1.0 / 60.0;      // simulated time per tick
  std::uint32_t sub_steps = 1;           // integration steps per tick (the paper: 1)
  std::uint32_t footprint = 1;           // k of BumpMap::footprint_normal (the paper: 1)
  double radius_m = 0.012;               // the droplet's footprint and drawn size

  // Throws SceneError "<prefix>.<field>: ..." for a non-positive mass, affinity, tick
  // or speed, a non-finite value, ε outside [0, 2], sub_steps or footprint outside
  // [1, 64], or a zero gravity.
  void validate(const std::string& prefix) const;
};

struct Droplet {
  Eigen::Vector3d position;  // on the plane, world coordinates
  Eigen::Vector3d velocity{0, 0, 0};
  std::uint64_t birth_tick = 0;
};

// What one (sub-)step saw, for tests and the bench.
struct StepResult {
  Eigen::Vector3d acceleration{0, 0, 0};
  bool bumpy = false;
};

// Advances `droplet` by dt seconds under bump normal `normal_world` (unit, world
// coordinates): eq. 2–9 once. Pure; the caller picks the normal.
StepResult step_with_normal(Droplet& droplet, const Eigen::Vector3d& normal_world, const PlaneFrame& plane,
                            const DropletPhysics& physics, double dt);

// Advances `droplet` by one tick: physics.sub_steps steps of tick_seconds / sub_steps,
// each with the (footprint-averaged) bump normal under the droplet.
void step_tick(Droplet& droplet, const BumpMap& bumps, const PlaneFrame& plane, const DropletPhysics& physics);

}  // namespace aquapool::render::droplet
