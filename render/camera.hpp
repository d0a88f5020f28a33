#pragma once
// The off-axis "window on world" camera of Kooima's Generalized Perspective Projection:
// a projector element (eye, the screen's lower-left, lower-right and upper-left
// corners, near, far, eye separation) and a channel's eye (mono, left, right) give a
// glFrustum-style projection and a view matrix. The formulas are in docs/RENDER.md.

#include <Eigen/Core>

#include "pools/elements.hpp"

namespace aquapool::render {

// Extents of the view volume on the near plane, in eye coordinates (glFrustum's l, r,
// b, t, n, f).
struct Frustum {
  double left = 0, right = 0, bottom = 0, top = 0, near_plane = 0, far_plane = 0;
};

struct Camera {
  Eigen::Vector3d eye;           // the eye this camera sees from, after the stereo offset
  Eigen::Vector3d screen_right;  // vr: unit vector lower-left → lower-right
  Eigen::Vector3d screen_up;     // vu: unit vector lower-left → upper-left, made ⟂ vr
  Eigen::Vector3d screen_normal; // vn = vr × vu, pointing from the screen to the eye
  Frustum frustum;
  Eigen::Matrix4d projection;    // frustum_matrix(frustum)
  Eigen::Matrix4d view;          // rotation into (vr, vu, vn) after translation by −eye
};

// Tolerances of make_camera's checks (world units and cosines).
inline constexpr double kMinScreenEdge = 1e-6;          // shorter edge: zero-area window
inline constexpr double kCollinearSine = 1e-6;          // |sin| of the corner angle below this: collinear
inline constexpr double kMaxCornerCosine = 1e-3;        // |cos| above this (≈ 0.057°): not a rectangle
inline constexpr double kMinEyeToScreenPlane = 1e-6;    // eye closer to the plane: eye in the screen plane

// Left and right eyes sit at −separation/2 and +separation/2 along vr from the
// element's eye (the midpoint between the eyes); mono uses the eye itself.
// Throws CameraError naming the problem: non-finite value, near ≤ 0, near ≥ far,
// negative separation, zero-area, collinear or non-perpendicular corners, an eye in
// the screen plane or behind the screen.
Camera make_camera(const pools::ProjectorElement& projector, pools::Eye eye);

// The glFrustum matrix of `f`.
Eigen::Matrix4d frustum_matrix(const Frustum& f);

}  // namespace aquapool::render
