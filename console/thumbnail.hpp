#pragma once
// A frame as the page shows it: scaled down to a width (area-averaged, so thin lines
// do not flicker in and out) and encoded as a baseline JPEG with stb_image_write.
// Pure computation, callable from any thread.

#include <cstdint>
#include <vector>

#include "node/frame_tap.hpp"

namespace aquapool::console {

// The width a thumbnail asked for `width` gets: within 32..frame width, rounded down
// to a multiple of 32, so that browsers of nearly the same size share one encoding.
std::uint32_t thumbnail_width(std::uint32_t asked, std::uint32_t frame_width);

// JPEG bytes of `frame` scaled to `width` (thumbnail_width of it), its aspect kept.
// Throws std::invalid_argument for an empty frame.
std::vector<std::uint8_t> encode_thumbnail(const node::TappedFrame& frame, std::uint32_t width, int quality = 80);

}  // namespace aquapool::console
