#include "render/image.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <string>

#include "render/error.hpp"

// The stb implementations live in this file only (one definition per program).
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_ONLY_HDR  // render/ibl/panorama.cpp reads Radiance .hdr panoramas
#include <stb/stb_image.h>

namespace aquapool::render {

namespace {

constexpr std::size_t kChannels = 4;

std::string describe(const Image& image) {
  return std::to_string(image.width()) + "x" + std::to_string(image.height());
}

}  // namespace

Image::Image(std::uint32_t width, std::uint32_t height, Rgba fill)
    : width_(width), height_(height), pixels_(std::size_t{width} * height * kChannels) {
  for (std::size_t i = 0; i < pixels_.size(); i += kChannels) {
    pixels_[i] = fill.r;
    pixels_[i + 1] = fill.g;
    pixels_[i + 2] = fill.b;
    pixels_[i + 3] = fill.a;
  }
}

std::size_t Image::offset(std::uint32_t x, std::uint32_t y) const {
  if (x >= width_ || y >= height_) {
    throw ImageError("Image: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                     ") outside a " + describe(*this) + " image");
  }
  return (std::size_t{y} * width_ + x) * kChannels;
}

Rgba Image::at(std::uint32_t x, std::uint32_t y) const {
  const std::size_t i = offset(x, y);
  return {pixels_[i], pixels_[i + 1], pixels_[i + 2], pixels_[i + 3]};
}

void Image::set(std::uint32_t x, std::uint32_t y, Rgba value) {
  const std::size_t i = offset(x, y);
  pixels_[i] = value.r;
  pixels_[i + 1] = value.g;
  pixels_[i + 2] = value.b;
  pixels_[i + 3] = value.a;
}

void write_png(const Image& image, const std::filesystem::path& path) {
  constexpr auto kIntMax = static_cast<std::uint32_t>(std::numeric_limits<int>::max() / 4);
  if (image.empty() || image.width() > kIntMax || image.height() > kIntMax) {
    throw ImageError("write_png: cannot write a " + describe(image) + " image to " + path.string());
  }
  const int w = static_cast<int>(image.width());
  const int h = static_cast<int>(image.height());
  if (stbi_write_png(path.c_str(), w, h, static_cast<int>(kChannels), image.bytes().data(),
                     w * static_cast<int>(kChannels)) == 0) {
    throw ImageError("write_png: cannot write " + path.string());
  }
}

namespace {

Image load_rgba(const std::filesystem::path& path, const char* caller) {
  int w = 0, h = 0, channels_in_file = 0;
  const std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> data(
      stbi_load(path.c_str(), &w, &h, &channels_in_file, static_cast<int>(kChannels)), &stbi_image_free);
  if (!data) {
    throw ImageError(std::string(caller) + ": cannot read " + path.string() + ": " + stbi_failure_reason());
  }
  Image image(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h));
  std::copy_n(data.get(), image.bytes().size(), image.bytes().begin());
  return image;
}

}  // namespace

Image read_png(const std::filesystem::path& path) { return load_rgba(path, "read_png"); }
Image read_image(const std::filesystem::path& path) { return load_rgba(path, "read_image"); }

std::size_t pixel_difference(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height()) {
    throw ImageError("pixel_difference: sizes differ, " + describe(a) + " vs " + describe(b));
  }
  std::size_t differing = 0;
  const auto& pa = a.bytes();
  const auto& pb = b.bytes();
  for (std::size_t i = 0; i < pa.size(); i += kChannels) {
    if (!std::equal(pa.begin() + static_cast<std::ptrdiff_t>(i),
                    pa.begin() + static_cast<std::ptrdiff_t>(i + kChannels),
                    pb.begin() + static_cast<std::ptrdiff_t>(i))) {
      ++differing;
    }
  }
  return differing;
}

Image difference_image(const Image& a, const Image& b) {
  // Checks the sizes before the loop below indexes b.
  pixel_difference(a, b);
  Image diff(a.width(), a.height());
  for (std::uint32_t y = 0; y < a.height(); ++y) {
    for (std::uint32_t x = 0; x < a.width(); ++x) {
      const Rgba pa = a.at(x, y);
      const auto dim = [](std::uint8_t c) { return static_cast<std::uint8_t>(c / 4); };
      diff.set(x, y, pa == b.at(x, y) ? Rgba{dim(pa.r), dim(pa.g), dim(pa.b), 255} : Rgba{255, 0, 0, 255});
    }
  }
  return diff;
}

void write_difference_png(const Image& a, const Image& b, const std::filesystem::path& path) {
  write_png(difference_image(a, b), path);
}

}  // namespace aquapool::render
