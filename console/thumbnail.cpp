#include "console/thumbnail.hpp"

#include <algorithm>
#include <stdexcept>

// Declarations only: the one definition of stb_image_write is in render/image.cpp.
#include <stb/stb_image_write.h>

namespace aquapool::console {
namespace {

void append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::uint32_t thumbnail_width(std::uint32_t asked, std::uint32_t frame_width) {
  const std::uint32_t capped = std::min(asked, frame_width);
  return std::max<std::uint32_t>(std::min<std::uint32_t>(32, frame_width), capped / 32 * 32);
}

std::vector<std::uint8_t> encode_thumbnail(const node::TappedFrame& frame, std::uint32_t width, int quality) {
  if (frame.width == 0 || frame.height == 0 || frame.rgba.size() < std::size_t{frame.width} * frame.height * 4) {
    throw std::invalid_argument("thumbnail of an empty frame");
  }
  const std::uint32_t w = thumbnail_width(width, frame.width);
  const std::uint32_t h = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::uint64_t{frame.height} * w / frame.width));
  std::vector<std::uint8_t> rgb(std::size_t{w} * h * 3);
  for (std::uint32_t y = 0; y < h; ++y) {
    const std::uint32_t y0 = static_cast<std::uint32_t>(std::uint64_t{y} * frame.height / h);
    const std::uint32_t y1 = std::max(y0 + 1, static_cast<std::uint32_t>(std::uint64_t{y + 1} * frame.height / h));
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::uint32_t x0 = static_cast<std::uint32_t>(std::uint64_t{x} * frame.width / w);
      const std::uint32_t x1 = std::max(x0 + 1, static_cast<std::uint32_t>(std::uint64_t{x + 1} * frame.width / w));
      std::uint32_t sum[3] = {0, 0, 0};
      for (std::uint32_t sy = y0; sy < y1; ++sy) {
        const std::uint8_t* row = frame.rgba.data() + (std::size_t{sy} * frame.width + x0) * 4;
        for (std::uint32_t sx = x0; sx < x1; ++sx, row += 4) {
          for (int c = 0; c < 3; ++c) sum[c] += row[c];
        }
      }
      const std::uint32_t n = (y1 - y0) * (x1 - x0);
      for (int c = 0; c < 3; ++c) rgb[(std::size_t{y} * w + x) * 3 + static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(sum[c] / n);
    }
  }
  std::vector<std::uint8_t> jpeg;
  if (stbi_write_jpg_to_func(append, &jpeg, static_cast<int>(w), static_cast<int>(h), 3, rgb.data(), quality) == 0) {
    throw std::runtime_error("stb_image_write could not encode a " + std::to_string(w) + "x" + std::to_string(h) + " JPEG");
  }
  return jpeg;
}

}  // namespace aquapool::console
