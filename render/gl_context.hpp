#pragma once
// The off-screen GL context, behind the smallest interface the renderer needs, so that
// scenes, effects and the camera never see the back end. Two back ends: OSMesa
// (osmesa_context.cpp, the only file that includes <GL/osmesa.h>), the default while
// Debian ships it, and EGL without a window, into a framebuffer object
// (egl_context.cpp): a GPU through EGL's device platform, else Mesa's surfaceless
// platform, which is what remains when OSMesa goes (Mesa removed it in 25.1).
//
// The context gives a compatibility-profile GL (fixed-function 1.x/2.1 calls work)
// with an RGBA8 colour buffer and a 24-bit depth buffer.
// Thread safety: none. A context is current on the thread that called make_current.

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "render/image.hpp"

namespace aquapool::render {

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  OffscreenContext() = default;
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Binds the context and its buffer to the calling thread. Throws ContextError.
  virtual void make_current() = 0;
  // Reallocates the colour and depth buffers (contents are undefined afterwards) and
  // makes the context current. Throws ContextError for a zero or oversized size.
  virtual void resize(std::uint32_t width, std::uint32_t height) = 0;
  virtual std::uint32_t width() const = 0;
  virtual std::uint32_t height() const = 0;
  // Waits for GL to finish and returns the colour buffer, top row first.
  virtual Image read_pixels() = 0;
};

enum class GlBackend { OsMesa, Egl };
std::optional<GlBackend> gl_backend_from_name(std::string_view name);  // "osmesa", "egl"
std::string_view gl_backend_name(GlBackend backend);

// Before the first context of the process is created this sets LP_NUM_THREADS=1 unless
// the environment already sets it: one llvmpipe rasterizer thread keeps frames
// bit-identical between processes (docs/RENDER.md). Throws ContextError.
std::unique_ptr<OffscreenContext> create_offscreen_context(std::uint32_t width, std::uint32_t height,
                                                           GlBackend backend = GlBackend::OsMesa);

}  // namespace aquapool::render
