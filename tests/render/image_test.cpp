#include "render/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "render/error.hpp"

namespace aquapool::render {
namespace {

Image gradient(std::uint32_t w, std::uint32_t h) {
  Image image(w, h);
  for (std::uint32_t y = 0; y < h; ++y) {
    for (std::uint32_t x = 0; x < w; ++x) {
      image.set(x, y, {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 11),
                       static_cast<std::uint8_t>(x + y), 255});
    }
  }
  return image;
}

TEST(ImageTest, IdenticalImagesHaveNoDifferingPixels) {
  EXPECT_EQ(pixel_difference(gradient(13, 7), gradient(13, 7)), 0u);
}

TEST(ImageTest, CountsPixelsNotChannels) {
  const Image a = gradient(13, 7);
  Image b = a;
  Rgba p = b.at(0, 0);
  p.r ^= 1;
  p.g ^= 1;  // two channels of one pixel: still one pixel
  b.set(0, 0, p);
  Rgba q = b.at(12, 6);
  q.a = 0;  // alpha alone counts
  b.set(12, 6, q);
  Rgba r = b.at(5, 3);
  r.b = static_cast<std::uint8_t>(r.b + 100);
  b.set(5, 3, r);
  EXPECT_EQ(pixel_difference(a, b), 3u);
  EXPECT_EQ(pixel_difference(b, a), 3u);
}

TEST(ImageTest, CountsEveryPixelOfOppositeImages) {
  EXPECT_EQ(pixel_difference(Image(8, 4, {0, 0, 0, 255}), Image(8, 4, {255, 255, 255, 255})), 32u);
}

TEST(ImageTest, DifferentSizesAreAnError) {
  try {
    pixel_difference(Image(4, 4), Image(4, 5));
    ADD_FAILURE() << "accepted";
  } catch (const ImageError& e) {
    EXPECT_STREQ(e.what(), "pixel_difference: sizes differ, 4x4 vs 4x5");
  }
  EXPECT_THROW(difference_image(Image(4, 4), Image(5, 4)), ImageError);
}

TEST(ImageTest, DifferenceImageMarksExactlyTheDifferingPixels) {
  const Image a = gradient(6, 5);
  Image b = a;
  b.set(2, 1, {1, 2, 3, 4});
  b.set(5, 4, {9, 9, 9, 9});
  const Image diff = difference_image(a, b);
  std::size_t red = 0;
  for (std::uint32_t y = 0; y < 5; ++y) {
    for (std::uint32_t x = 0; x < 6; ++x) {
      if (diff.at(x, y) == Rgba{255, 0, 0, 255}) ++red;
    }
  }
  EXPECT_EQ(red, 2u);
  EXPECT_EQ(diff.at(2, 1), (Rgba{255, 0, 0, 255}));
  EXPECT_EQ(diff.at(5, 4), (Rgba{255, 0, 0, 255}));
  EXPECT_EQ(diff.at(1, 1).g, a.at(1, 1).g / 4);
}

TEST(ImageTest, PngRoundTripKeepsEveryByteAndTheRowOrder) {
  const Image a = gradient(17, 9);
  const auto path = std::filesystem::path(::testing::TempDir()) / ("image_" + std::to_string(::getpid()) + ".png");
  write_png(a, path);
  const Image b = read_png(path);
  std::filesystem::remove(path);
  EXPECT_EQ(b.width(), 17u);
  EXPECT_EQ(b.height(), 9u);
  EXPECT_EQ(pixel_difference(a, b), 0u);
  EXPECT_EQ(b.at(0, 8), a.at(0, 8));  // row 0 is the top row, in memory and in the file
}

TEST(ImageTest, IoErrorsNameTheFile) {
  try {
    read_png("/nonexistent/x.png");
    ADD_FAILURE() << "accepted";
  } catch (const ImageError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("read_png: cannot read /nonexistent/x.png", 0), 0u) << e.what();
  }
  EXPECT_THROW(write_png(Image(2, 2), "/nonexistent/dir/x.png"), ImageError);
  EXPECT_THROW(write_png(Image(), "/tmp/empty.png"), ImageError);
}

TEST(ImageTest, PixelAccessOutsideIsAnError) {
  Image image(3, 2);
  EXPECT_THROW(image.at(3, 0), ImageError);
  EXPECT_THROW(image.set(0, 2, {}), ImageError);
}

}  // namespace
}  // namespace aquapool::render
