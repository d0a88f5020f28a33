#include "console/thumbnail.hpp"

#include <gtest/gtest.h>

// Declarations only: the one definition is in render/image.cpp.
#include <stb/stb_image.h>

namespace aquapool::console {
namespace {

TEST(ThumbnailTest, WidthsAreMultiplesOf32WithinTheFrame) {
  const struct {
    std::uint32_t asked, frame, got;
  } cases[] = {{320, 1600, 320}, {333, 1600, 320}, {10, 1600, 32}, {5000, 1600, 1600}, {100, 20, 20}};
  for (const auto& c : cases) EXPECT_EQ(thumbnail_width(c.asked, c.frame), c.got) << c.asked << " of " << c.frame;
}

TEST(ThumbnailTest, AFrameBecomesAJpegOfTheAskedWidthAndItsColours) {
  node::TappedFrame frame;
  frame.width = 256;
  frame.height = 128;
  frame.rgba.resize(256 * 128 * 4);
  for (std::size_t p = 0; p < 256 * 128; ++p) {
    const bool left = p % 256 < 128;
    frame.rgba[p * 4 + 0] = left ? 250 : 0;
    frame.rgba[p * 4 + 2] = left ? 0 : 250;
    frame.rgba[p * 4 + 3] = 255;
  }
  const auto jpeg = encode_thumbnail(frame, 64);
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(jpeg.data(), static_cast<int>(jpeg.size()), &w, &h, &channels, 3);
  ASSERT_NE(pixels, nullptr);
  EXPECT_EQ(w, 64);
  EXPECT_EQ(h, 32);
  const auto at = [&](int x, int y, int c) { return pixels[(y * w + x) * 3 + c]; };
  EXPECT_GT(at(8, 16, 0), 200);  // red on the left
  EXPECT_GT(at(56, 16, 2), 200);  // blue on the right
  stbi_image_free(pixels);
}

TEST(ThumbnailTest, AnEmptyFrameIsRefused) {
  EXPECT_THROW(encode_thumbnail(node::TappedFrame{}, 64), std::invalid_argument);
}

}  // namespace
}  // namespace aquapool::console
