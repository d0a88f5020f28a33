#include <gtest/gtest.h>

#include "tracking/sample_line.hpp"
#include "tracking/stale_watch.hpp"
#include "tracking/tracking_config.hpp"

namespace aquapool::tracking {
namespace {

TEST(SampleLineTest, OverlongAndGarbageLinesAreMalformedNotFatal) {
  const struct {
    std::string line;
    const char* message;
  } cases[] = {
      {std::string(600, '1'), "longer than 512"},
      {"\x01\x02\xff", "1 fields"},
      {"1,2,3,4,5,6,7,8,9,10,11", "11 fields"},
      {"0,-1,0,0,0,0,0,0,1,0", "field 'sensor': not a number"},
      {"inf,0,0,0,0,0,0,0,1,0", "field 'time_s': not finite"},
      {"0,0,0,0,0,0,0,0,1,x", "field 'buttons'"},
  };
  for (const auto& c : cases) {
    const auto parsed = parse_sample_line(c.line, 4);
    ASSERT_TRUE(std::holds_alternative<std::string>(parsed)) << c.line;
    EXPECT_NE(std::get<std::string>(parsed).find(c.message), std::string::npos) << std::get<std::string>(parsed);
  }
  EXPECT_TRUE(std::holds_alternative<NoSample>(parse_sample_line("  # header", 4)));
  EXPECT_TRUE(std::holds_alternative<Sample>(parse_sample_line(" 1.5 , 3, 0,0,0, 0,0,0,1, 0\r", 4)));
}

TEST(SampleLineTest, ASensorElementCarriesThePoseAndTheStamp) {
  const auto sample = std::get<Sample>(parse_sample_line("0,1,1,2,3,0,0,0,1,5", 2));
  const auto e = to_sensor_element(sample, 42);
  EXPECT_EQ(e.id, 1u);
  EXPECT_EQ(e.buttons, 5u);
  EXPECT_EQ(e.timestamp_ns, 42);
  EXPECT_EQ(e.position, (pools::Vec3{1, 2, 3}));
  EXPECT_EQ(e.orientation, (std::array<float, 4>{0, 0, 0, 1}));
}

TEST(StaleWatchTest, ReportsEachChangeOnce) {
  StaleWatch watch(500);
  EXPECT_FALSE(watch.observe(0, 1000, 1200));                        // fresh, as it started
  EXPECT_EQ(watch.observe(0, 1000, 1600), Freshness::Stale);         // silent 600 > 500
  EXPECT_FALSE(watch.observe(0, 1000, 2600));                        // still stale: said already
  EXPECT_FALSE(watch.observe(1, 2500, 2600));                        // another sensor, fresh
  EXPECT_EQ(watch.observe(0, 2550, 2600), Freshness::Fresh);         // updates again
}

TEST(WalkTest, TheWalkIsAFunctionOfSeedAndTimeAndStaysNearItsCentre) {
  WalkSpec spec;
  spec.centre = {1, 0.5, -1};
  spec.radius = {0.4, 0.3};
  spec.seed = 7;
  const SyntheticWalk a(spec), b(spec);
  spec.seed = 8;
  const SyntheticWalk other(spec);
  for (double t : {0.0, 1.3, 17.9}) {
    EXPECT_EQ(a.at(t).position, b.at(t).position);
    EXPECT_TRUE(a.at(t).orientation.isApprox(b.at(t).orientation));
    EXPECT_NE(a.at(t).position, other.at(t).position);
    EXPECT_LE(std::abs(a.at(t).position.x() - 1), 0.4 + 1e-12);
    EXPECT_LE(std::abs(a.at(t).position.z() + 1), 0.3 + 1e-12);
    EXPECT_NEAR(a.at(t).orientation.norm(), 1, 1e-12);
  }
}

TEST(WalkTest, BrokenTrackingSectionsNameTheField) {
  const struct {
    const char* json;
    const char* message;
  } cases[] = {
      {R"({"users": []})", "tracking.users: expected a non-empty array"},
      {R"({"users": [{"radius": [-1, 0]}]})", "tracking.users[0].radius: must be finite and ≥ 0"},
      {R"({"users": [{}, {"centre": [0, "a", 0]}]})", "tracking.users[1].centre: expected numbers"},
      {R"({"rate_hz": 0, "users": [{}]})", "tracking.rate_hz"},
      {R"({"seed": -3, "users": [{}]})", "tracking.seed"},
  };
  for (const auto& c : cases) {
    try {
      tracking_config_from_json(nlohmann::json::parse(c.json));
      ADD_FAILURE() << c.json;
    } catch (const TrackingError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  const auto config = tracking_config_from_json(nlohmann::json::parse(R"({"seed": 5, "users": [{}, {}]})"));
  EXPECT_EQ(config.users[1].seed, 6u);
}

}  // namespace
}  // namespace aquapool::tracking
