// The OSMesa back end of OffscreenContext: everything OSMesa-specific is in this file.

#include <GL/osmesa.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "render/error.hpp"
#include "render/gl_backends.hpp"

namespace aquapool::render {

namespace {

constexpr std::size_t kBytesPerPixel = 4;

void pin_rasterizer_threads() {
  // llvmpipe reads LP_NUM_THREADS when its screen is created, i.e. with the first
  // context of the process; overwrite = 0 keeps a value the user chose.
  setenv("LP_NUM_THREADS", "1", 0);
}

class OsMesaContext final : public OffscreenContext {
 public:
  OsMesaContext(std::uint32_t width, std::uint32_t height) {
    check_context_size("OSMesa context", width, height);
    pin_rasterizer_threads();
    const int attributes[] = {
        OSMESA_FORMAT, OSMESA_RGBA,
        OSMESA_DEPTH_BITS, 24,
        OSMESA_STENCIL_BITS, 0,
        OSMESA_ACCUM_BITS, 0,
        OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION, 2,
        OSMESA_CONTEXT_MINOR_VERSION, 1,
        0,
    };
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) {
      throw ContextError("OSMesaCreateContextAttribs failed (RGBA8, depth 24, compatibility GL 2.1)");
    }
    resize(width, height);
  }

  ~OsMesaContext() override {
    // Unbind first so the thread is not left current on a destroyed context.
    if (OSMesaGetCurrentContext() == context_) {
      OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    }
    OSMesaDestroyContext(context_);
  }

  void make_current() override {
    if (OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, static_cast<GLsizei>(width_),
                          static_cast<GLsizei>(height_)) == GL_FALSE) {
      throw ContextError("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                         std::to_string(height_) + " buffer");
    }
    note_made_current(this);
  }

  void resize(std::uint32_t width, std::uint32_t height) override {
    check_context_size("OSMesa context", width, height);
    width_ = width;
    height_ = height;
    buffer_.assign(std::size_t{width} * height * kBytesPerPixel, 0);
    make_current();
  }

  std::uint32_t width() const override { return width_; }
  std::uint32_t height() const override { return height_; }

  Image read_pixels() override {
    make_current();
    glFinish();
    // OSMesa's buffer has its first row at the bottom (OSMESA_Y_UP defaults to 1).
    return image_from_bottom_up(buffer_.data(), width_, height_);
  }

 private:
  OSMesaContext context_ = nullptr;
  std::uint32_t width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<OffscreenContext> create_osmesa_context(std::uint32_t width, std::uint32_t height) {
  return std::make_unique<OsMesaContext>(width, height);
}

}  // namespace aquapool::render
