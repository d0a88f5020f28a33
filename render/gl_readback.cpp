#include <GL/gl.h>

#include <algorithm>
#include <string>

#include "render/error.hpp"
#include "render/gl_backends.hpp"

namespace aquapool::render {

namespace {
constexpr std::size_t kBytesPerPixel = 4;
constexpr std::uint32_t kMaxSide = 16384;  // OSMesa's own limit (SWRAST_MAX_WIDTH/HEIGHT in Mesa 22)
}  // namespace

void check_context_size(std::string_view what, std::uint32_t width, std::uint32_t height) {
  if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide) {
    throw ContextError(std::string(what) + ": size " + std::to_string(width) + "x" + std::to_string(height) +
                       " must be between 1x1 and " + std::to_string(kMaxSide) + "x" + std::to_string(kMaxSide));
  }
}

Image image_from_bottom_up(const std::uint8_t* rgba, std::uint32_t width, std::uint32_t height) {
  Image image(width, height);
  const std::size_t row = std::size_t{width} * kBytesPerPixel;
  for (std::uint32_t y = 0; y < height; ++y) {
    std::copy_n(rgba + (height - 1 - y) * row, row, image.bytes().begin() + static_cast<std::ptrdiff_t>(y * row));
  }
  return image;
}

Image read_current_framebuffer(std::uint32_t width, std::uint32_t height) {
  glFinish();
  // Read straight into the image and turned upright in place: one frame-sized buffer,
  // not two. Each is fresh memory the kernel must fault in, which on a virtual
  // machine cost more than the drawing (8 ms of a window's 10 ms fan frame).
  Image image(width, height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, static_cast<GLsizei>(width), static_cast<GLsizei>(height), GL_RGBA, GL_UNSIGNED_BYTE,
               image.bytes().data());
  const std::size_t row = std::size_t{width} * kBytesPerPixel;
  auto top = image.bytes().begin();
  auto bottom = image.bytes().end() - static_cast<std::ptrdiff_t>(row);
  for (; top < bottom; top += static_cast<std::ptrdiff_t>(row), bottom -= static_cast<std::ptrdiff_t>(row)) {
    std::swap_ranges(top, top + static_cast<std::ptrdiff_t>(row), bottom);
  }
  return image;
}

namespace {
thread_local const OffscreenContext* made_current = nullptr;
}  // namespace

void note_made_current(const OffscreenContext* context) { made_current = context; }
const OffscreenContext* last_made_current() { return made_current; }

}  // namespace aquapool::render
