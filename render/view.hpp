#pragma once
// A scene's default view: the window-on-world a tool or a test uses when no projector
// pool provides one. Render nodes take their projector and pipe from the pools instead.

#include <array>
#include <cstdint>

#include "pools/elements.hpp"

namespace aquapool::render {

struct View {
  std::array<double, 3> eye{0, 0, 2};
  std::array<double, 3> screen_center{0, 0, 0};
  double screen_height = 1.2;  // world units; the width follows the image's aspect ratio
  double near_plane = 0.1;
  double far_plane = 100;
};

// A screen through view.screen_center facing the eye, world +y as its up direction,
// screen_height tall and as wide as width/height asks. The scene parser has checked
// that the eye is not straight above or below the centre.
pools::ProjectorElement projector_for_view(const View& view, std::uint32_t width, std::uint32_t height);

// A display of one channel covering it all, showing projector element 0.
pools::PipeElement single_channel_pipe(std::uint32_t width, std::uint32_t height, pools::Eye eye = pools::Eye::Mono);

// A display split in two: the left eye in the left half, the right eye in the right
// half (width must be even), both showing projector element 0.
pools::PipeElement side_by_side_stereo_pipe(std::uint32_t width, std::uint32_t height);

}  // namespace aquapool::render
