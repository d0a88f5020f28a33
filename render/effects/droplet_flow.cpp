#include "render/effects/droplet_flow.hpp"

#include <GL/gl.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "render/error.hpp"
#include "render/json_reader.hpp"
#include "render/objects/bump_surface.hpp"

namespace aquapool::render {

namespace {

// A droplet is a sphere squashed along the plane's normal (a drop sits low), with few
// facets: at 800×600 it covers a dozen pixels, and llvmpipe pays per vertex.
constexpr int kSlices = 10, kStacks = 6;
constexpr double kFlattening = 0.6;

struct SphereMesh {
  std::vector<float> points;  // unit sphere, xyz per vertex; the normals are the same
  std::vector<GLuint> indices;
};

const SphereMesh& unit_sphere() {
  static const SphereMesh mesh = [] {
    SphereMesh m;
    for (int i = 0; i <= kStacks; ++i) {
      const double theta = std::numbers::pi * i / kStacks;
      for (int j = 0; j <= kSlices; ++j) {
        const double phi = 2 * std::numbers::pi * j / kSlices;
        m.points.push_back(static_cast<float>(std::sin(theta) * std::cos(phi)));
        m.points.push_back(static_cast<float>(std::sin(theta) * std::sin(phi)));
        m.points.push_back(static_cast<float>(std::cos(theta)));
      }
    }
    for (int i = 0; i < kStacks; ++i) {
      for (int j = 0; j < kSlices; ++j) {
        const auto a = static_cast<GLuint>(i * (kSlices + 1) + j), b = a + kSlices + 1;
        m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
      }
    }
    return m;
  }();
  return mesh;
}

void set_light(const Eigen::Vector3d& towards_light) {
  // Set while the modelview holds the camera's view: the direction is in world space.
  const std::array<GLfloat, 4> direction{static_cast<GLfloat>(towards_light.x()), static_cast<GLfloat>(towards_light.y()),
                                         static_cast<GLfloat>(towards_light.z()), 0.0f};
  const std::array<GLfloat, 4> ambient{0.15f, 0.15f, 0.18f, 1}, diffuse{0.7f, 0.75f, 0.8f, 1}, specular{1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, direction.data());
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient.data());
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse.data());
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular.data());
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
}

void set_material(const Color& color) {
  const std::array<GLfloat, 4> diffuse{color[0], color[1], color[2], 1}, specular{1, 1, 1, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse.data());
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular.data());
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 90.0f);
}

}  // namespace

DropletFlow::DropletFlow(std::string pool, std::string surface_id, droplet::DropletPhysics physics,
                         droplet::Spawning spawning, Color color)
    : pool_(std::move(pool)), surface_id_(std::move(surface_id)), physics_(physics), spawning_(spawning), color_(color) {}

void DropletFlow::connect(const WorldParts& parts) {
  for (BumpSurface* surface : parts.objects_of_type<BumpSurface>()) {
    if (surface_id_.empty() || surface->id() == surface_id_) {
      surface_ = surface;
      break;
    }
  }
  if (surface_ == nullptr) {
    throw SceneError(std::string(kDropletFlowType) + ": the scene has no bump_surface" +
                     (surface_id_.empty() ? "" : " with id \"" + surface_id_ + "\""));
  }
  simulation_ = std::make_unique<droplet::DropletSimulation>(surface_->bumps(), surface_->plane(), physics_, spawning_);
  attach_trails();
}

void DropletFlow::enable_trails(std::uint32_t dry_ticks) {
  trail_dry_ticks_ = dry_ticks;
  attach_trails();
}

void DropletFlow::attach_trails() {
  if (trail_dry_ticks_ == 0 || !simulation_) return;
  simulation_->enable_wet_map(trail_dry_ticks_);
  surface_->show_wetness(simulation_->wet_map());
}

const droplet::DropletSimulation& DropletFlow::simulation() const {
  if (!simulation_) throw SceneError(std::string(kDropletFlowType) + ": not connected to a World");
  return *simulation_;
}

void DropletFlow::step(const SimulationInput& input) {
  if (simulation_) simulation_->advance_to(input.tick);
}

void DropletFlow::draw(const DrawContext&) const {
  if (!simulation_) return;
  const SphereMesh& sphere = unit_sphere();
  const droplet::PlaneFrame& plane = simulation_->plane();
  set_light(surface_->look().light_direction.normalized());
  set_material(color_);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);  // the squash scales the normals
  glShadeModel(GL_SMOOTH);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, sphere.points.data());
  glNormalPointer(GL_FLOAT, 0, sphere.points.data());
  const double r = physics_.radius_m;
  // Columns: the plane's right, up and (squashed) normal, so the drop lies on the plane.
  const std::array<double, 16> basis_base{plane.right.x() * r, plane.right.y() * r, plane.right.z() * r, 0,
                                          plane.up.x() * r, plane.up.y() * r, plane.up.z() * r, 0,
                                          plane.normal.x() * r * kFlattening, plane.normal.y() * r * kFlattening,
                                          plane.normal.z() * r * kFlattening, 0, 0, 0, 0, 1};
  for (const droplet::Droplet& d : simulation_->droplets()) {
    std::array<double, 16> m = basis_base;
    const Eigen::Vector3d centre = d.position + plane.normal * (r * kFlattening * 0.5);
    m[12] = centre.x();
    m[13] = centre.y();
    m[14] = centre.z();
    glPushMatrix();
    glMultMatrixd(m.data());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(sphere.indices.size()), GL_UNSIGNED_INT, sphere.indices.data());
    glPopMatrix();
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

std::unique_ptr<Effect> make_droplet_flow(const EffectSpec& spec, const Scene&) {
  JsonReader params(spec.params, spec.path);
  std::string pool = params.string("pool", "droplet");
  if (pool.empty()) params.fail("pool", "must name a data pool, got \"\"");
  std::string surface = params.string("surface", "");
  droplet::DropletPhysics physics;
  physics.mass_kg = params.positive("mass", physics.mass_kg);
  physics.affinity = params.positive("affinity", physics.affinity);
  const auto g = params.vec3("gravity", std::array<double, 3>{0, -9.81, 0});
  physics.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
  if (!(physics.gravity.norm() > 0)) params.fail("gravity", "must not be the zero vector");
  physics.max_speed = params.positive("max_speed", physics.max_speed);
  physics.bumpy_speed = params.positive("bumpy_speed", physics.bumpy_speed);
  physics.bumpy_epsilon = params.number("bumpy_epsilon", physics.bumpy_epsilon);
  if (!(physics.bumpy_epsilon >= 0 && physics.bumpy_epsilon <= 2)) {
    params.fail("bumpy_epsilon", "must be in [0, 2] (N·N' lies in [-1, 1]), got " + std::to_string(physics.bumpy_epsilon));
  }
  physics.tick_seconds = params.positive("tick_seconds", physics.tick_seconds);
  physics.sub_steps = params.integer("sub_steps", 1, 64, physics.sub_steps);
  physics.footprint = params.integer("footprint", 1, 64, physics.footprint);
  physics.radius_m = params.positive("radius", physics.radius_m);
  droplet::Spawning spawning;
  spawning.rate_per_second = params.number("rate", spawning.rate_per_second);
  if (!(spawning.rate_per_second >= 0 && spawning.rate_per_second <= 1e6)) {
    params.fail("rate", "must be in [0, 1e6] droplets per second, got " + std::to_string(spawning.rate_per_second));
  }
  spawning.initial = params.integer("initial", 0, 100'000, 0);
  spawning.lifetime_ticks = params.integer("lifetime_ticks", 1, 1'000'000, spawning.lifetime_ticks);
  spawning.seed = params.integer("seed", 0, 0xFFFFFFFFu, 1);
  const Color color = params.color("color", Color{0.75f, 0.85f, 0.95f});
  params.finish({"type"});
  physics.validate(spec.path);
  spawning.validate(spec.path);
  return std::make_unique<DropletFlow>(std::move(pool), std::move(surface), physics, spawning, color);
}

}  // namespace aquapool::render
