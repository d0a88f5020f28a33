#include "render/gl_context.hpp"

#include "render/gl_backends.hpp"

namespace aquapool::render {

std::optional<GlBackend> gl_backend_from_name(std::string_view name) {
  if (name == "osmesa") return GlBackend::OsMesa;
  if (name == "egl") return GlBackend::Egl;
  return std::nullopt;
}

std::string_view gl_backend_name(GlBackend backend) { return backend == GlBackend::Egl ? "egl" : "osmesa"; }

std::unique_ptr<OffscreenContext> create_offscreen_context(std::uint32_t width, std::uint32_t height,
                                                           GlBackend backend) {
  return backend == GlBackend::Egl ? create_egl_context(width, height) : create_osmesa_context(width, height);
}

}  // namespace aquapool::render
