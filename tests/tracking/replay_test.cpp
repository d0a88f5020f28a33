#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "render/view.hpp"
#include "tracking/binding.hpp"
#include "tracking/replay_file.hpp"

namespace aquapool::tracking {
namespace {

class ReplayTest : public ::testing::Test {
 protected:
  std::filesystem::path file = std::filesystem::temp_directory_path() /
                               ("aquapool-replay-" + std::to_string(getpid()) + ".csv");
  void write(const std::string& text) { std::ofstream(file) << text; }
  void TearDown() override { std::filesystem::remove(file); }
};

TEST_F(ReplayTest, AKnownRecordingReproducesKnownEyes) {
  // Sensor 0 stands at (1, 1.5, 2) looking ahead, then turns 90° left (yaw about +y:
  // q = (0, sin 45°, 0, cos 45°)); sensor 1 is still.
  write(
      "# time_s,sensor,x,y,z,qx,qy,qz,qw,buttons\n"
      "0.00,0,1,1.5,2,0,0,0,1,0\n"
      "0.00,1,-1,1.5,2,0,0,0,1,0\n"
      "0.02,0,1,1.5,2,0,0.70710678,0,0.70710678,3\n");
  const auto recording = load_recording(file, 2);
  EXPECT_TRUE(recording.malformed.empty());
  ASSERT_EQ(recording.samples.size(), 3u);
  EXPECT_EQ(recording.samples[2].buttons, 3u);

  pools::ProjectorElement projector;
  projector.sensor = 0;
  projector.head_to_eye = {0, -0.1f, -0.1f};
  projector.eye_separation = 0.06f;
  const std::vector<pools::ProjectorElement> projectors{projector};
  const auto pipe = render::side_by_side_stereo_pipe(64, 32);
  const struct {
    std::size_t sample;
    pools::Vec3 left, right;
  } cases[] = {
      {0, {0.97f, 1.4f, 1.9f}, {1.03f, 1.4f, 1.9f}},  // facing −z: eyes 10 cm ahead, apart along x
      {2, {0.9f, 1.4f, 2.03f}, {0.9f, 1.4f, 1.97f}},  // facing −x: ahead is −x, right is −z
  };
  for (const auto& c : cases) {
    std::vector<std::optional<Pose>> poses{recording.samples[c.sample].pose};
    const auto view = bind_eyes(pipe, projectors, poses);
    const auto& left = view.projectors[view.pipe.channels[0].projector].eye;
    const auto& right = view.projectors[view.pipe.channels[1].projector].eye;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(left[static_cast<std::size_t>(i)], c.left[static_cast<std::size_t>(i)], 1e-6) << c.sample << " " << i;
      EXPECT_NEAR(right[static_cast<std::size_t>(i)], c.right[static_cast<std::size_t>(i)], 1e-6) << c.sample << " " << i;
    }
  }
}

TEST_F(ReplayTest, MalformedLinesAreCountedWithTheirLineNumbersAndTheRestReplays) {
  write(
      "0.1,0,0,0,0,0,0,0,1,0\n"
      "0.1,0,0,0,0,0,0,0,1\n"                // 9 fields
      "0.2,0,0,abc,0,0,0,0,1,0\n"            // not a number
      "0.3,0,0,nan,0,0,0,0,1,0\n"            // NaN position
      "0.4,0,0,0,0,0,0,0,3,0\n"              // not a rotation
      "0.5,4,0,0,0,0,0,0,1,0\n"              // no such sensor
      "0.05,0,0,0,0,0,0,0,1,0\n"             // time goes back
      "\n"
      "0.6,0,1,0,0,0,0,0,1.02,0\n");         // near-unit quaternion: normalised, kept
  const auto recording = load_recording(file, 2);
  ASSERT_EQ(recording.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(recording.samples[1].time_s, 0.6);
  ASSERT_EQ(recording.malformed.size(), 6u);
  const char* expected[] = {":2: 9 fields", ":3: field 'y': not a number", ":4: sensor position is not finite",
                            ":5: sensor orientation has length 3", ":6: field 'sensor': 4 is not below",
                            ":7: time_s 0.05"};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NE(recording.malformed[i].find(expected[i]), std::string::npos) << recording.malformed[i];
  }
}

TEST_F(ReplayTest, AMissingFileIsAClearError) {
  try {
    load_recording("/nonexistent/track.csv", 1);
    FAIL();
  } catch (const TrackingError& e) {
    EXPECT_STREQ(e.what(), "cannot read tracking file /nonexistent/track.csv");
  }
}

}  // namespace
}  // namespace aquapool::tracking
