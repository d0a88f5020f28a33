#include "render/effects/droplet_flow.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "render/error.hpp"
#include "render/glsl_program.hpp"
#include "render/json_reader.hpp"
#include "render/objects/bump_surface.hpp"

namespace aquapool::render {

namespace {

// Droplets are sphere impostors: one point sprite each, shaded per fragment as a lit,
// shiny sphere. At 800×600 a droplet covers a dozen pixels, and llvmpipe pays per
// triangle: a thousand meshed spheres cost it more than a frame.
constexpr const char* kVertexShader = R"(#version 120
uniform float radius_px;  // the sprite's radius in pixels at eye distance 1
void main() {
  vec4 eye = gl_ModelViewMatrix * gl_Vertex;
  gl_Position = gl_ProjectionMatrix * eye;
  gl_PointSize = 2.0 * radius_px / -eye.z;
}
)";

constexpr const char* kFragmentShader = R"(#version 120
uniform vec3 light_eye;
uniform vec3 color;
void main() {
  vec2 xy = gl_PointCoord * 2.0 - 1.0;
  xy.y = -xy.y;
  float rr = dot(xy, xy);
  if (rr > 1.0) discard;
  vec3 n = vec3(xy, sqrt(1.0 - rr));
  vec3 l = normalize(light_eye);
  vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
  float diffuse = max(dot(n, l), 0.0);
  float specular = pow(max(dot(n, h), 0.0), 90.0);
  gl_FragColor = vec4(color * (0.25 + 0.75 * diffuse) + vec3(specular), 1.0);
}
)";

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

void DropletFlow::draw(const DrawContext& context) const {
  if (!simulation_ || simulation_->droplets().empty()) return;
  if (program_ == 0 || glIsProgram(program_) != GL_TRUE) {
    program_ = build_glsl_program("droplet_flow", kVertexShader, kFragmentShader);
  }
  const droplet::PlaneFrame& plane = simulation_->plane();
  const double r = physics_.radius_m;
  std::vector<float>& points = draw_points_;
  points.clear();
  for (const droplet::Droplet& d : simulation_->droplets()) {
    const Eigen::Vector3f centre = (d.position + plane.normal * r).cast<float>();  // resting on the plane
    points.insert(points.end(), {centre.x(), centre.y(), centre.z()});
  }
  const Eigen::Vector3d light = context.camera.view.topLeftCorner<3, 3>() * surface_->look().light_direction;
  glUseProgram(program_);
  glUniform1f(glGetUniformLocation(program_, "radius_px"),
              static_cast<float>(r * context.viewport_height * context.camera.projection(1, 1) / 2));
  glUniform3f(glGetUniformLocation(program_, "light_eye"), static_cast<float>(light.x()), static_cast<float>(light.y()),
              static_cast<float>(light.z()));
  glUniform3f(glGetUniformLocation(program_, "color"), color_[0], color_[1], color_[2]);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_POINT_SPRITE);
  glEnable(GL_VERTEX_PROGRAM_POINT_SIZE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, points.data());
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points.size() / 3));
  glDisableClientState(GL_VERTEX_ARRAY);
  glUseProgram(0);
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
