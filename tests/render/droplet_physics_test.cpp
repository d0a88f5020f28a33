#include "render/droplet/droplet_physics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "render/error.hpp"

namespace aquapool::render::droplet {
namespace {

// A map whose heights are h(x, y) at texel centres.
template <class Height>
BumpMap map_of(std::uint32_t w, std::uint32_t h, Eigen::Vector2d size, Height height) {
  std::vector<float> heights;
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) heights.push_back(static_cast<float>(height(x, y)));
  return BumpMap(w, h, std::move(heights), size);
}

BumpMap flat_map() { return map_of(16, 16, {1, 1}, [](auto, auto) { return 0.0; }); }

// Bumps everywhere: ridges and dips a few millimetres high, 8 per metre.
BumpMap bumpy_map() {
  return map_of(128, 128, {1, 1}, [](std::uint32_t x, std::uint32_t y) {
    return 0.003 * std::sin(x * 0.4) * std::cos(y * 0.3);
  });
}

bool finite(const Droplet& d) { return d.position.allFinite() && d.velocity.allFinite(); }
double off_plane(const Droplet& d, const PlaneFrame& plane) { return std::abs((d.position - plane.origin).dot(plane.normal)); }

Droplet at(const PlaneFrame& plane, double s, double t) { return {.position = plane.point(s, t)}; }

TEST(DropletPhysicsTest, ValidateRejectsBadParametersNamingTheField) {
  const struct {
    const char* field;
    void (*spoil)(DropletPhysics&);
  } cases[] = {
      {"mass", [](DropletPhysics& p) { p.mass_kg = 0; }},
      {"mass", [](DropletPhysics& p) { p.mass_kg = -1; }},
      {"affinity", [](DropletPhysics& p) { p.affinity = 0; }},
      {"affinity", [](DropletPhysics& p) { p.affinity = -0.5; }},
      {"affinity", [](DropletPhysics& p) { p.affinity = std::numeric_limits<double>::infinity(); }},
      {"gravity", [](DropletPhysics& p) { p.gravity = Eigen::Vector3d::Zero(); }},
      {"max_speed", [](DropletPhysics& p) { p.max_speed = 0; }},
      {"bumpy_epsilon", [](DropletPhysics& p) { p.bumpy_epsilon = 3; }},
      {"tick_seconds", [](DropletPhysics& p) { p.tick_seconds = std::nan(""); }},
      {"sub_steps", [](DropletPhysics& p) { p.sub_steps = 0; }},
      {"footprint", [](DropletPhysics& p) { p.footprint = 65; }},
      {"radius", [](DropletPhysics& p) { p.radius_m = -0.01; }},
  };
  for (const auto& c : cases) {
    DropletPhysics physics;
    c.spoil(physics);
    try {
      physics.validate("effects[0]");
      ADD_FAILURE() << c.field << " accepted";
    } catch (const SceneError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string("effects[0].") + c.field + ": ", 0), 0u) << e.what();
    }
  }
  EXPECT_NO_THROW(DropletPhysics{}.validate("effects[0]"));
}

TEST(DropletPhysicsTest, TiltedFrameIsOrthonormalWithNormalTowardsViewer) {
  for (double tilt : {0.0, 30.0, 75.0, 90.0}) {
    const PlaneFrame f = PlaneFrame::tilted({0, 0, 0}, {1.6, 1.2}, tilt);
    EXPECT_NEAR(f.right.dot(f.up), 0, 1e-15);
    EXPECT_NEAR(f.normal.norm(), 1, 1e-15);
    EXPECT_NEAR(f.normal.y(), std::cos(tilt * M_PI / 180), 1e-15);
    const Eigen::Vector2d st = f.coordinates(f.point(0.25, 0.75));
    EXPECT_NEAR(st.x(), 0.25, 1e-15);
    EXPECT_NEAR(st.y(), 0.75, 1e-15);
  }
}

TEST(DropletPhysicsTest, OnAFlatSlopeADropletRunsStraightDownUpToMaxSpeed) {
  const PlaneFrame plane = PlaneFrame::tilted({0, 0, 0}, {1, 1}, 60);
  const BumpMap bumps = flat_map();
  DropletPhysics physics;
  Droplet d = at(plane, 0.5, 0.99);
  double previous_t = 1;
  for (int i = 0; i < 200; ++i) {
    step_tick(d, bumps, plane, physics);
    const Eigen::Vector2d st = plane.coordinates(d.position);
    EXPECT_NEAR(st.x(), 0.5, 1e-12);
    EXPECT_LT(st.y(), previous_t);
    previous_t = st.y();
  }
  EXPECT_NEAR(d.velocity.norm(), physics.max_speed, 1e-12);
}

TEST(DropletPhysicsTest, AccelerationFollowsEq5WithUnitDirection) {
  const PlaneFrame plane = PlaneFrame::tilted({0, 0, 0}, {1, 1}, 90);  // a wall: dp = gravity
  DropletPhysics physics;
  physics.affinity = 0.25;
  Droplet d = at(plane, 0.5, 0.5);
  const StepResult r = step_with_normal(d, plane.normal, plane, physics, 0.01);
  EXPECT_NEAR(r.acceleration.y(), -9.81 * 0.75, 1e-12);
  EXPECT_NEAR(r.acceleration.x(), 0, 1e-15);
  EXPECT_FALSE(r.bumpy);
}

TEST(DropletPhysicsTest, HorizontalPlaneGivesNoNanAndNoMotion) {
  const PlaneFrame plane = PlaneFrame::tilted({0, 0, 0}, {1, 1}, 0);  // f_ext ∥ N': T undefined
  const BumpMap bumps = flat_map();
  Droplet d = at(plane, 0.3, 0.6);
  const Eigen::Vector3d start = d.position;
  for (int i = 0; i < 1000; ++i) step_tick(d, bumps, plane, DropletPhysics{});
  EXPECT_TRUE(finite(d));
  EXPECT_EQ(d.position, start);
  EXPECT_EQ(d.velocity, Eigen::Vector3d::Zero());
}

TEST(DropletPhysicsTest, HorizontalBumpyPlaneStaysFiniteAndOnThePlane) {
  const PlaneFrame plane = PlaneFrame::tilted({0, 0, 0}, {1, 1}, 0);
  const BumpMap bumps = bumpy_map();
  Droplet d = at(plane, 0.41, 0.57);
  for (int i = 0; i < 2000; ++i) step_tick(d, bumps, plane, DropletPhysics{});
  EXPECT_TRUE(finite(d));
  EXPECT_LT(off_plane(d, plane), 1e-12);
}

TEST(DropletPhysicsTest, BumpNormalAlongGravityGivesNoAcceleration) {
  const PlaneFrame plane = PlaneFrame::tilted({0, 0, 0}, {1, 1}, 45);
  Droplet d = at(plane, 0.5, 0.5);
  const StepResult r = step_with_normal(d, Eigen::Vector3d(0, 1, 0), plane, DropletPhysics{}, 1.0 / 60);
  EXPECT_EQ(r.acceleration, Eigen::Vector3d::Zero());
  EXPECT_TRUE(finite(d));
  EXPECT_EQ(d.velocity, Eigen::Vector3d::Zero());
}

TEST(DropletPhysicsTest, BumpNormalOppositeToThePlaneNormalIsBumpyAndSlow) {
  const PlaneFrame plane = PlaneFrame::tilted({0, 0, 0}, {1, 1}, 70);
  DropletPhysics physics;
  Droplet d = at(plane, 0.5, 0.9);
  d.velocity = -plane.up * 10;  // far too fast
  for (int i = 0; i < 10; ++i) {
    const StepResult r = step_with_normal(d, -plane.normal, plane, physics, 1.0 / 60);
    EXPECT_TRUE(r.bumpy);
    EXPECT_TRUE(finite(d));
    EXPECT_LE(d.velocity.norm(), physics.bumpy_speed * (1 + 1e-12));
  }
  EXPECT_LT(off_plane(d, plane), 1e-12);
}

TEST(DropletPhysicsTest, HugeAffinityHoldsTheDropletStill) {
  const PlaneFrame plane = PlaneFrame::tilted({0, 0, 0}, {1, 1}, 80);
  DropletPhysics physics;
  physics.affinity = 1e300;
  const BumpMap bumps = bumpy_map();
  Droplet d = at(plane, 0.5, 0.5);
  const Eigen::Vector3d start = d.position;
  for (int i = 0; i < 100; ++i) step_tick(d, bumps, plane, physics);
  EXPECT_TRUE(finite(d));
  EXPECT_EQ(d.position, start);
}

TEST(DropletPhysicsTest, DropletsAtBordersAndCornersStayFinite) {
  const PlaneFrame plane = PlaneFrame::tilted({0, 0, 0}, {1, 1}, 75);
  const BumpMap bumps = bumpy_map();
  DropletPhysics physics;
  physics.footprint = 5;  // samples reach past the border
  for (double s : {0.0, 1e-9, 0.5, 1 - 1e-9, 1.0}) {
    for (double t : {0.0, 1e-9, 0.5, 1 - 1e-9, 1.0}) {
      Droplet d = at(plane, s, t);
      for (int i = 0; i < 50; ++i) step_tick(d, bumps, plane, physics);
      EXPECT_TRUE(finite(d)) << s << ", " << t;
      EXPECT_LT(off_plane(d, plane), 1e-12);
    }
  }
}

TEST(DropletPhysicsTest, TenThousandDropletsForTenThousandStepsStayFiniteAndOnThePlane) {
  const PlaneFrame plane = PlaneFrame::tilted({0, 0, 0}, {1, 1}, 75);
  const BumpMap bumps = bumpy_map();
  DropletPhysics physics;
  std::vector<Droplet> droplets;
  for (int i = 0; i < 10'000; ++i) droplets.push_back(at(plane, (i % 100) / 99.0, (i / 100) / 99.0));
  for (int step = 0; step < 10'000; ++step) {
    for (Droplet& d : droplets) step_tick(d, bumps, plane, physics);
  }
  double worst = 0;
  for (const Droplet& d : droplets) {
    ASSERT_TRUE(finite(d));
    worst = std::max(worst, off_plane(d, plane));
    EXPECT_LE(d.velocity.norm(), physics.max_speed * (1 + 1e-12));
  }
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace aquapool::render::droplet
