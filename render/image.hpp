#pragma once
// An RGBA8 image, stored top row first (the order of PNG files and of people), plus PNG
// I/O and the pixel-difference count that the coherence benchmark reports, as the AQUA
// paper does: superimpose two frames and count the pixels that differ.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace aquapool::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

class Image {
 public:
  Image() = default;
  Image(std::uint32_t width, std::uint32_t height, Rgba fill = {});

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  bool empty() const { return pixels_.empty(); }

  Rgba at(std::uint32_t x, std::uint32_t y) const;
  void set(std::uint32_t x, std::uint32_t y, Rgba value);

  // Four bytes per pixel, rows top to bottom, no padding.
  std::vector<std::uint8_t>& bytes() { return pixels_; }
  const std::vector<std::uint8_t>& bytes() const { return pixels_; }

  friend bool operator==(const Image&, const Image&) = default;

 private:
  std::size_t offset(std::uint32_t x, std::uint32_t y) const;

  std::uint32_t width_ = 0, height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

// Throw ImageError naming the file when it cannot be written or read.
void write_png(const Image& image, const std::filesystem::path& path);
Image read_png(const std::filesystem::path& path);
// A PNG or a JPEG (textures from Debian packages), to RGBA8.
Image read_image(const std::filesystem::path& path);

// Pixels where any channel differs. Throws ImageError if the sizes differ.
std::size_t pixel_difference(const Image& a, const Image& b);

// `a` dimmed to a quarter, with every pixel that differs from `b` in pure red: what a
// failing golden test writes so a person sees where the frames disagree.
Image difference_image(const Image& a, const Image& b);
void write_difference_png(const Image& a, const Image& b, const std::filesystem::path& path);

}  // namespace aquapool::render
