#include "render/objects/daylight.hpp"

#include <GL/gl.h>

namespace aquapool::render {

void enable_light0_with_colour_material() {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
}

void enable_daylight() {
  enable_light0_with_colour_material();
  // w = 0: a direction (towards the light), in world coordinates because the modelview
  // holds the camera's view when this runs.
  const GLfloat direction[4] = {-0.35f, 1.0f, -0.55f, 0.0f};
  const GLfloat diffuse[4] = {0.62f, 0.62f, 0.62f, 1.0f};
  const GLfloat ambient[4] = {0.42f, 0.42f, 0.45f, 1.0f};
  const GLfloat none[4] = {0, 0, 0, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
}

}  // namespace aquapool::render
