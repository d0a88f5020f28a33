#pragma once
// Draws one frame of a scene for one display. No sockets: the caller brings the pool
// values (pipe, projectors) and the World it stepped to the frame's input.

#include <span>

#include "pools/elements.hpp"
#include "render/effect.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"
#include "render/world.hpp"

namespace aquapool::render {

// Clears the display to the scene's background, then draws every channel of `pipe` in
// its viewport with the camera of projectors[channel.projector] and channel.eye
// (stereo: a Left and a Right channel). Viewports are in display pixels with (0, 0)
// at the top-left corner, like the returned image. Resizes `context` to the pipe's
// size if needed. Fans are drawn first, in scene order, later ones on top (no depth
// test: a fan scene is flat); then World::draw draws the other objects and the effects.
// Throws RenderError for a pipe that does not fit (no channels, more than
// kMaxChannels, an empty or out-of-display viewport, a projector index out of range)
// or a state that does not match the scene, and CameraError (prefixed with the
// channel) for a projector that gives no camera.
Image render_frame(OffscreenContext& context, const World& world, const pools::PipeElement& pipe,
                   std::span<const pools::ProjectorElement> projectors);

}  // namespace aquapool::render
