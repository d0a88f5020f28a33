#pragma once
// Fan geometry, drawn with fixed-function GL in flat colours (no lighting, no
// blending): a guard ring, `blades` paddles (blade 0 in the accent colour) and a hub,
// bright on a dark background so that pixel-difference counts are crisp.

#include "render/scene.hpp"

namespace aquapool::render {

// Draws `fan` turned by angle_deg about its axis, in the current modelview.
// Needs a current GL context; leaves the matrix stack as it found it.
void draw_fan(const Fan& fan, double angle_deg, const Color& background);

}  // namespace aquapool::render
