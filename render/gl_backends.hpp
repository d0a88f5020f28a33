#pragma once
// The back ends behind create_offscreen_context (gl_context.hpp) and what they share.
// Internal to render/.

#include <cstdint>
#include <memory>
#include <string_view>

#include "render/gl_context.hpp"
#include "render/image.hpp"

namespace aquapool::render {

std::unique_ptr<OffscreenContext> create_osmesa_context(std::uint32_t width, std::uint32_t height);
std::unique_ptr<OffscreenContext> create_egl_context(std::uint32_t width, std::uint32_t height);

// Throws ContextError "<what>: size WxH must be between 1x1 and 16384x16384".
void check_context_size(std::string_view what, std::uint32_t width, std::uint32_t height);

// An image from RGBA8 rows stored bottom row first, as GL keeps them.
Image image_from_bottom_up(const std::uint8_t* rgba, std::uint32_t width, std::uint32_t height);

// Which back end's context this thread made current last. OSMesa binds its context
// past GLVND, which then still takes a window's context for the current one; a window
// that was not the last one bound must release before it binds again. Each back end's
// make_current notes itself.
void note_made_current(const OffscreenContext* context);
const OffscreenContext* last_made_current();

// glFinish, then the current read buffer of the current context, top row first.
Image read_current_framebuffer(std::uint32_t width, std::uint32_t height);

}  // namespace aquapool::render
