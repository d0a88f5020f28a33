#include <gtest/gtest.h>

#include <filesystem>

#include "tests/render/gl_test_support.hpp"

namespace aquapool::render {
namespace {

// Same machine, same Mesa: llvmpipe with one rasterizer thread is deterministic, so the
// golden frame must match exactly. Another CPU (vendor, SIMD width) or another
// Mesa/LLVM may move edge pixels; there, regenerate with
// tests/render/regenerate_golden.sh after looking at the new image, rather than
// raising this number.
constexpr std::size_t kAllowedDifferingPixels = 0;

TEST(GoldenFanGLTest, FanAt30DegreesMatchesTheGoldenFrame) {
  const auto golden_path = test::kSourceDir / "tests" / "render" / "golden" / "fan_30deg_800x600.png";
  const Scene scene = load_scene(test::kSourceDir / "scenes" / "fan.json");
  auto context = create_offscreen_context(800, 600);
  const Image actual = test::render_at(*context, scene, 30, 800, 600);
  const Image golden = read_png(golden_path);
  ASSERT_EQ(golden.width(), actual.width());
  ASSERT_EQ(golden.height(), actual.height());

  const std::size_t differing = pixel_difference(golden, actual);
  if (differing > kAllowedDifferingPixels) {
    std::filesystem::create_directories(test::kOutputDir);
    const auto actual_path = test::kOutputDir / "fan_30deg_800x600.actual.png";
    const auto diff_path = test::kOutputDir / "fan_30deg_800x600.diff.png";
    write_png(actual, actual_path);
    write_difference_png(golden, actual, diff_path);
    ADD_FAILURE() << differing << " pixels differ from " << golden_path << " (allowed " << kAllowedDifferingPixels
                  << "); actual frame: " << actual_path << ", differing pixels in red: " << diff_path;
  }
}

}  // namespace
}  // namespace aquapool::render
