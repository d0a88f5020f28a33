#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tracking/pose.hpp"
#include "tracking/sensor_history.hpp"

namespace aquapool::tracking {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

std::string rejection(const pools::Vec3& position, const std::array<float, 4>& q) {
  try {
    validated_pose(position, q);
  } catch (const TrackingError& e) {
    return e.what();
  }
  return "";
}

TEST(PoseTest, AQuaternionCloseToUnitLengthIsNormalised) {
  const Pose pose = validated_pose({1, 2, 3}, {0, 0.7071068f * 1.05f, 0, 0.7071068f * 1.05f});
  EXPECT_NEAR(pose.orientation.norm(), 1.0, 1e-12);
  EXPECT_NEAR(pose.orientation.y(), std::sqrt(0.5), 1e-6);
  EXPECT_DOUBLE_EQ(pose.position.z(), 3.0);
}

TEST(PoseTest, BadPosesAreRejectedNamingWhatIsWrong) {
  const struct {
    const char* name;
    pools::Vec3 position;
    std::array<float, 4> q;
    const char* message;
  } cases[] = {
      {"NaN position", {0, kNaN, 0}, {0, 0, 0, 1}, "position is not finite"},
      {"infinite position", {kInf, 0, 0}, {0, 0, 0, 1}, "position is not finite"},
      {"NaN orientation", {0, 0, 0}, {0, 0, kNaN, 1}, "orientation is not finite"},
      {"zero quaternion", {0, 0, 0}, {0, 0, 0, 0}, "has length 0.0"},
      {"twice unit length", {0, 0, 0}, {0, 0, 0, 2}, "has length 2.0"},
      {"half unit length", {0, 0, 0}, {0, 0, 0, 0.5f}, "has length 0.5"},
  };
  for (const auto& c : cases) {
    EXPECT_NE(rejection(c.position, c.q).find(c.message), std::string::npos) << c.name << ": " << rejection(c.position, c.q);
  }
}

TEST(PoseTest, TheHistoryKeepsTheLastValidSampleWhenANaNPoseArrives) {
  SensorHistory history;
  auto version = [](std::uint64_t v, std::int64_t t, float x) {
    auto out = std::make_shared<SensorVersion>();
    out->version = v;
    out->present_at_ns = t;
    out->sensors.resize(1);
    out->sensors[0].timestamp_ns = t;
    out->sensors[0].position = {x, 0, 0};
    return out;
  };
  history.push(version(1, 100, 1.0f));
  history.push(version(2, 200, kNaN));
  const auto samples = history.samples(0, 2, 3);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].time_ns, 100);
  EXPECT_DOUBLE_EQ(samples[0].pose.position.x(), 1.0);
}

// It once kept ignoring every version below the old ones, and head tracking froze
// until the new server's versions caught up.
TEST(PoseTest, TheHistoryStartsOverWhenARestartedServerNumbersVersionsAfresh) {
  SensorHistory history;
  auto version = [](std::uint64_t v, std::int64_t t) {
    auto out = std::make_shared<SensorVersion>();
    out->version = v;
    out->present_at_ns = t;
    out->sensors.resize(1);
    out->sensors[0].timestamp_ns = t;
    return out;
  };
  history.push(version(500, 100));
  history.push(version(501, 200));
  history.push(version(1, 300));  // aquapoold restarted without a journal
  ASSERT_NE(history.newest(), nullptr);
  EXPECT_EQ(history.newest()->version, 1u);
  const auto samples = history.samples(0, 1, 3);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].time_ns, 300) << "the old server's samples are not mixed in";
}

TEST(PoseTest, AnUnchangedSensorInLaterVersionsIsOneSample) {
  SensorHistory history;
  for (std::uint64_t v = 1; v <= 4; ++v) {
    auto out = std::make_shared<SensorVersion>();
    out->version = v;
    out->sensors.resize(2);
    out->sensors[0].timestamp_ns = v <= 2 ? 10 : 30;   // sensor 0 changed once
    out->sensors[1].timestamp_ns = static_cast<std::int64_t>(v);  // sensor 1 every version
    history.push(out);
  }
  EXPECT_EQ(history.samples(0, 4, 3).size(), 2u);
  EXPECT_EQ(history.samples(1, 4, 3).size(), 3u);
  EXPECT_EQ(history.samples(1, 2, 3).size(), 2u);
}

}  // namespace
}  // namespace aquapool::tracking
