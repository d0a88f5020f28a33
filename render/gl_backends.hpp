#pragma once
// The back ends behind create_offscreen_context (gl_context.hpp). Internal to render/.

#include <cstdint>
#include <memory>

#include "render/gl_context.hpp"

namespace aquapool::render {

std::unique_ptr<OffscreenContext> create_osmesa_context(std::uint32_t width, std::uint32_t height);
std::unique_ptr<OffscreenContext> create_egl_context(std::uint32_t width, std::uint32_t height);

}  // namespace aquapool::render
