#include "render/objects/fan.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aquapool::render {

namespace {

// Proportions of a unit-radius fan.
constexpr double kRingInner = 1.06, kRingOuter = 1.12;
constexpr double kBladeRoot = 0.16;      // radius where a blade starts, under the hub
constexpr double kBladeRootHalfWidth = 0.07;
constexpr double kBladeTipMaxHalfAngle = 24.0;  // degrees; narrower when blades crowd
constexpr double kHubRadius = 0.24, kCapRadius = 0.08;
// Curve detail of a fan of scale 0.5 (the paper's single fan); smaller fans get
// proportionally fewer segments, so a grid of 200 costs what its pixels need, not 200
// full-detail fans (llvmpipe pays per triangle).
constexpr int kCircleSegments = 96;
constexpr int kTipSegments = 16;
constexpr double kFullDetailScale = 0.5;

int segments_for(int full, double scale, int minimum) {
  return std::clamp(static_cast<int>(std::lround(full * scale / kFullDetailScale)), minimum, full);
}
constexpr double kRingDim = 0.45;

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

void set_color(const Color& c) { glColor3f(c[0], c[1], c[2]); }

void vertex_polar(double radius, double angle_rad) {
  glVertex2d(radius * std::cos(angle_rad), radius * std::sin(angle_rad));
}

void disc(double radius, int segments) {
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(0, 0);
  for (int i = 0; i <= segments; ++i) vertex_polar(radius, 2 * std::numbers::pi * i / segments);
  glEnd();
}

void ring(double inner, double outer, int segments) {
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= segments; ++i) {
    const double a = 2 * std::numbers::pi * i / segments;
    vertex_polar(outer, a);
    vertex_polar(inner, a);
  }
  glEnd();
}

// A convex paddle from the hub to a rounded tip, centred on angle_rad.
void blade(double angle_rad, double tip_half_angle_rad, int tip_segments) {
  const double root_half_angle = std::atan2(kBladeRootHalfWidth, kBladeRoot);
  glBegin(GL_TRIANGLE_FAN);
  vertex_polar(kBladeRoot, angle_rad);
  vertex_polar(kBladeRoot, angle_rad - root_half_angle);
  for (int i = 0; i <= tip_segments; ++i) {
    vertex_polar(1.0, angle_rad - tip_half_angle_rad + 2 * tip_half_angle_rad * i / tip_segments);
  }
  vertex_polar(kBladeRoot, angle_rad + root_half_angle);
  glEnd();
}

}  // namespace

void draw_fan(const Fan& fan, double angle_deg, const Color& background) {
  glPushMatrix();
  glTranslated(fan.position[0], fan.position[1], fan.position[2]);
  glScaled(fan.scale, fan.scale, fan.scale);
  const int circle = segments_for(kCircleSegments, fan.scale, 24);
  const int tip = segments_for(kTipSegments, fan.scale, 4);

  set_color({fan.color[0] * static_cast<float>(kRingDim), fan.color[1] * static_cast<float>(kRingDim),
             fan.color[2] * static_cast<float>(kRingDim)});
  ring(kRingInner, kRingOuter, circle);

  // Blades may fill at most 60% of the circle, so neighbours never touch.
  const double spacing = 360.0 / fan.blades;
  const double tip_half_angle = radians(std::min(kBladeTipMaxHalfAngle, 0.3 * spacing));
  for (std::uint32_t k = 0; k < fan.blades; ++k) {
    set_color(k == 0 ? fan.accent_color : fan.color);
    blade(radians(angle_deg + spacing * k), tip_half_angle, tip);
  }

  set_color(fan.hub_color);
  disc(kHubRadius, circle);
  set_color(background);
  disc(kCapRadius, circle);
  glPopMatrix();
}

}  // namespace aquapool::render
