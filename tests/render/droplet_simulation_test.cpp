#include "render/droplet/droplet_simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace aquapool::render::droplet {
namespace {

std::shared_ptr<const BumpMap> bumps() {
  std::vector<float> heights;
  for (std::uint32_t y = 0; y < 96; ++y)
    for (std::uint32_t x = 0; x < 128; ++x)
      heights.push_back(0.004f * std::sin(static_cast<float>(x) * 0.35f) * std::cos(static_cast<float>(y) * 0.27f));
  return std::make_shared<const BumpMap>(128, 96, std::move(heights), Eigen::Vector2d(1.6, 1.2));
}

DropletSimulation simulation(bool trails = false) {
  Spawning spawning;
  spawning.rate_per_second = 90;
  spawning.initial = 50;
  spawning.lifetime_ticks = 400;
  spawning.seed = 7;
  DropletSimulation sim(bumps(), PlaneFrame::tilted({0, 0, 0}, {1.6, 1.2}, 75), DropletPhysics{}, spawning);
  if (trails) sim.enable_wet_map(150);
  return sim;
}

void expect_same(const DropletSimulation& a, const DropletSimulation& b) {
  ASSERT_EQ(a.droplets().size(), b.droplets().size());
  for (std::size_t i = 0; i < a.droplets().size(); ++i) {
    EXPECT_EQ(a.droplets()[i].position, b.droplets()[i].position) << i;  // bit for bit
    EXPECT_EQ(a.droplets()[i].velocity, b.droplets()[i].velocity) << i;
    EXPECT_EQ(a.droplets()[i].birth_tick, b.droplets()[i].birth_tick) << i;
  }
  ASSERT_EQ(a.wet_map() != nullptr, b.wet_map() != nullptr);
  if (a.wet_map()) {
    std::vector<std::uint8_t> wa, wb;
    a.wet_map()->wetness(*a.tick(), wa);
    b.wet_map()->wetness(*b.tick(), wb);
    EXPECT_EQ(wa, wb);
  }
}

TEST(DropletSimulationTest, LateJoinerAndTickSkipperHoldTheDropletsOfOneThatSawEveryTick) {
  for (bool trails : {false, true}) {
    DropletSimulation every = simulation(trails), skipper = simulation(trails), late = simulation(trails);
    for (std::uint64_t t = 0; t <= 1500; ++t) every.advance_to(t);
    for (std::uint64_t t = 0; t <= 1500; t += 1 + t % 7) skipper.advance_to(t);
    skipper.advance_to(1500);
    late.advance_to(1500);
    ASSERT_GT(every.droplets().size(), 50u);
    expect_same(every, skipper);
    expect_same(every, late);
  }
}

TEST(DropletSimulationTest, CatchingUpSimulatesAtMostTheWindow) {
  DropletSimulation sim = simulation(true);
  sim.advance_to(10'000'000);
  EXPECT_LE(sim.ticks_simulated(), 400u + 150u + 1u);
  EXPECT_GT(sim.droplets().size(), 0u);
}

TEST(DropletSimulationTest, ATickThatGoesBackStartsAfresh) {
  DropletSimulation back = simulation(true), fresh = simulation(true);
  back.advance_to(900);
  back.advance_to(300);
  fresh.advance_to(300);
  expect_same(back, fresh);
}

TEST(DropletSimulationTest, DropletsAppearAtTheRateNearTheTopAndLeaveAtTheEdges) {
  Spawning spawning;
  spawning.rate_per_second = 60;
  spawning.lifetime_ticks = 1'000'000;
  DropletSimulation sim(bumps(), PlaneFrame::tilted({0, 0, 0}, {1.6, 1.2}, 75), DropletPhysics{}, spawning);
  sim.advance_to(59);  // one second at 60 ticks per second
  EXPECT_EQ(sim.droplets().size(), 60u);
  for (const Droplet& d : sim.droplets()) {
    const Eigen::Vector2d st = sim.plane().coordinates(d.position);
    EXPECT_GT(st.y(), 0.7);
  }
  // Much later, every droplet alive is one born recently enough to be still on the plane.
  sim.advance_to(5000);
  for (const Droplet& d : sim.droplets()) {
    const Eigen::Vector2d st = sim.plane().coordinates(d.position);
    EXPECT_TRUE(st.x() >= 0 && st.x() <= 1 && st.y() >= 0 && st.y() <= 1);
    EXPECT_LT(5000 - d.birth_tick, 4000u);
  }
}

TEST(DropletSimulationTest, NoWetMapExistsUnlessTrailsAskForOne) {
  DropletSimulation sim = simulation(false);
  sim.advance_to(200);
  EXPECT_EQ(sim.wet_map(), nullptr);
  sim.enable_wet_map(100);
  ASSERT_NE(sim.wet_map(), nullptr);
  sim.advance_to(200);
  std::vector<std::uint8_t> wet;
  sim.wet_map()->wetness(200, wet);
  EXPECT_GT(std::count_if(wet.begin(), wet.end(), [](std::uint8_t w) { return w > 0; }), 100);
}

TEST(DropletSimulationTest, DifferentSeedsGiveDifferentDroplets) {
  Spawning a, b;
  b.seed = 2;
  DropletSimulation sa(bumps(), PlaneFrame::tilted({0, 0, 0}, {1.6, 1.2}, 75), DropletPhysics{}, a);
  DropletSimulation sb(bumps(), PlaneFrame::tilted({0, 0, 0}, {1.6, 1.2}, 75), DropletPhysics{}, b);
  sa.advance_to(100);
  sb.advance_to(100);
  ASSERT_EQ(sa.droplets().size(), sb.droplets().size());
  EXPECT_NE(sa.droplets()[0].position, sb.droplets()[0].position);
}

}  // namespace
}  // namespace aquapool::render::droplet
