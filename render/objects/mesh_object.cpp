#include "render/objects/mesh_object.hpp"

#include <GL/gl.h>

#include <numbers>

#include <Eigen/Geometry>

#include "render/json_reader.hpp"
#include "render/objects/daylight.hpp"
#include "render/mesh/mesh_file.hpp"

namespace aquapool::render {

namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// A light from above the viewer's right shoulder: the mesh reads as a solid before any
// lighting effect is declared.
void draw_default_lit(const mesh::TriangleMesh& mesh, const Color& albedo) {
  const GLfloat direction[4] = {0.4f, 0.6f, 1.0f, 0.0f};
  const GLfloat white[4] = {0.85f, 0.85f, 0.85f, 1.0f};
  const GLfloat ambient[4] = {0.15f, 0.15f, 0.15f, 1.0f};
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, direction);  // in eye space: fixed to the viewer
  glPopMatrix();
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  enable_light0_with_colour_material();
  glColor3f(albedo[0], albedo[1], albedo[2]);
  draw_triangles(mesh, nullptr);
}

}  // namespace

MeshObject::MeshObject(std::string id, mesh::TriangleMesh loaded, Placement placement, Color albedo,
                       std::optional<mesh::TorusShape> torus)
    : SceneObject(std::move(id)),
      loaded_(std::move(loaded)),
      placement_(placement),
      albedo_(albedo),
      torus_(torus) {}

Eigen::Matrix3d MeshObject::rotation() const {
  return (Eigen::AngleAxisd(radians(placement_.tilt_deg), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(radians(placement_.turn_deg), Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

void draw_triangles(const mesh::TriangleMesh& mesh, const float* colors) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(Eigen::Vector3f), mesh.positions.data());
  glNormalPointer(GL_FLOAT, sizeof(Eigen::Vector3f), mesh.normals.data());
  if (colors) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, colors);
  }
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, mesh.indices.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void MeshObject::draw(const DrawContext& context) const {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glMatrixMode(GL_MODELVIEW);
  glTranslated(placement_.position.x(), placement_.position.y(), placement_.position.z());
  glRotated(placement_.tilt_deg, 1, 0, 0);
  glRotated(placement_.turn_deg, 0, 1, 0);
  glScaled(placement_.scale, placement_.scale, placement_.scale);
  if (shading_) {
    shading_->draw(drawn(), rotation(), albedo_, context);
  } else {
    draw_default_lit(drawn(), albedo_);
  }
}

std::unique_ptr<SceneObject> make_mesh_object(const ObjectSpec& spec, const Scene& scene) {
  (void)scene;
  JsonReader params(spec.params, spec.path);
  const std::string id = params.string("id");
  mesh::TriangleMesh loaded;
  std::optional<mesh::TorusShape> torus;
  if (params.has("file") == params.has("torus")) params.fail("file", "give exactly one of \"file\" and \"torus\"");
  if (params.has("file")) {
    try {
      loaded = mesh::load_mesh(params.string("file"));
    } catch (const mesh::MeshError& e) {
      params.fail("file", e.what());
    }
  } else {
    JsonReader shape(params.child("torus"), params.path_of("torus"));
    torus = mesh::TorusShape{};
    torus->major_radius = shape.positive("major_radius", torus->major_radius);
    torus->minor_radius = shape.positive("minor_radius", torus->minor_radius);
    torus->major_segments = shape.integer("major_segments", 3, 4096, torus->major_segments);
    torus->minor_segments = shape.integer("minor_segments", 3, 4096, torus->minor_segments);
    shape.finish();
    try {
      loaded = mesh::make_torus(*torus);
    } catch (const mesh::MeshError& e) {
      params.fail("torus", e.what());
    }
  }
  MeshObject::Placement placement;
  const auto position = params.vec3("position", std::array<double, 3>{0, 0, 0});
  placement.position = {position[0], position[1], position[2]};
  placement.scale = params.positive("scale", 1.0);
  placement.tilt_deg = params.number("tilt_deg", 0.0);
  placement.turn_deg = params.number("turn_deg", 0.0);
  const Color albedo = params.color("color", Color{0.8f, 0.8f, 0.8f});
  params.finish({"type"});
  return std::make_unique<MeshObject>(id, std::move(loaded), placement, albedo, torus);
}

}  // namespace aquapool::render
