#pragma once
// One overcast-day light for the street and its snow, so that both are shaded alike:
// a directional light from the sky behind the viewer, strong ambient (snow days are
// flat-lit). Enables GL lighting with glColor as the ambient and diffuse material.
// Needs a current GL context; the caller's glPushAttrib restores what it changes.

namespace aquapool::render {

void enable_daylight();

// The fixed-function set-up every lit object shares, whatever its light: GL_LIGHT0 on,
// normals renormalised, glColor as ambient and diffuse material, both faces lit.
void enable_light0_with_colour_material();

}  // namespace aquapool::render
