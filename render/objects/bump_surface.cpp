#include "render/objects/bump_surface.hpp"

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

namespace aquapool::render {

namespace {

constexpr const char* kDefaultTexture = "/usr/share/assimp/models/IRRMesh/crackedground_1-6.jpg";

constexpr const char* kVertexShader = R"(#version 120
varying vec2 st;
varying vec3 eye_position;
void main() {
  st = gl_MultiTexCoord0.xy;
  eye_position = (gl_ModelViewMatrix * gl_Vertex).xyz;
  gl_Position = ftransform();
}
)";

// The bump normal is stored in the plane's frame; right/up/normal_eye carry that frame
// into eye space, where the light and the view direction are.
constexpr const char* kFragmentShader = R"(#version 120
uniform sampler2D color_map;
uniform sampler2D normal_map;
uniform sampler2D wet_map;
uniform float has_wet;
uniform vec3 right_eye, up_eye, normal_eye, light_eye;
uniform float ambient, diffuse, shininess, base_gloss, wet_gloss;
varying vec2 st;
varying vec3 eye_position;
void main() {
  vec3 b = texture2D(normal_map, st).xyz * 2.0 - 1.0;
  vec3 n = normalize(b.x * right_eye + b.y * up_eye + b.z * normal_eye);
  vec3 l = normalize(light_eye);
  vec3 h = normalize(l + normalize(-eye_position));
  float wet = has_wet * texture2D(wet_map, st).r;
  vec3 albedo = texture2D(color_map, vec2(st.x, 1.0 - st.y)).rgb * (1.0 - 0.4 * wet);
  float lit = ambient + diffuse * max(dot(n, l), 0.0);
  float gloss = base_gloss + wet_gloss * wet;
  float specular = gloss * pow(max(dot(n, h), 0.0), shininess * (1.0 + 2.0 * wet));
  gl_FragColor = vec4(albedo * lit + vec3(specular), 1.0);
}
)";

GLuint make_texture(GLint internal_format, GLenum format, std::uint32_t w, std::uint32_t h, const void* data) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, internal_format, static_cast<GLsizei>(w), static_cast<GLsizei>(h), 0, format,
               GL_UNSIGNED_BYTE, data);
  return id;
}

std::vector<std::uint8_t> encode_normals(const droplet::BumpMap& bumps) {
  std::vector<std::uint8_t> rgb;
  rgb.reserve(std::size_t{bumps.width()} * bumps.height() * 3);
  for (std::uint32_t y = 0; y < bumps.height(); ++y) {
    for (std::uint32_t x = 0; x < bumps.width(); ++x) {
      for (int c = 0; c < 3; ++c) {
        rgb.push_back(static_cast<std::uint8_t>(std::lround((bumps.normal_at(x, y)[c] * 0.5f + 0.5f) * 255.0f)));
      }
    }
  }
  return rgb;
}

void uniform_vec3(GLuint program, const char* name, const Eigen::Vector3d& v) {
  glUniform3f(glGetUniformLocation(program, name), static_cast<float>(v.x()), static_cast<float>(v.y()),
              static_cast<float>(v.z()));
}

void uniform_float(GLuint program, const char* name, double v) {
  glUniform1f(glGetUniformLocation(program, name), static_cast<float>(v));
}

Eigen::Vector3d array_vector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

droplet::Luminance texture_luminance(const Image& texture) {
  droplet::Luminance out{texture.width(), texture.height(), std::vector<float>(std::size_t{texture.width()} * texture.height())};
  for (std::uint32_t y = 0; y < texture.height(); ++y) {
    for (std::uint32_t x = 0; x < texture.width(); ++x) {
      const Rgba p = texture.at(x, y);
      out.values[std::size_t{texture.height() - 1 - y} * texture.width() + x] =
          (0.2126f * static_cast<float>(p.r) + 0.7152f * static_cast<float>(p.g) + 0.0722f * static_cast<float>(p.b)) /
          255.0f;
    }
  }
  return out;
}

struct BumpSurface::GlState {
  GLuint program = 0, color = 0, normals = 0, wet = 0;
  std::vector<std::uint8_t> wetness;  // the wet map's bytes for the frame being drawn
};

BumpSurface::BumpSurface(std::string id, Image texture, std::shared_ptr<const droplet::BumpMap> bumps,
                         droplet::PlaneFrame plane, SurfaceLook look)
    : SceneObject(std::move(id)),
      texture_(std::move(texture)),
      bumps_(std::move(bumps)),
      plane_(plane),
      look_(look),
      gl_(std::make_unique<GlState>()) {}

BumpSurface::~BumpSurface() = default;

void BumpSurface::draw(const DrawContext& context) const {
  GlState& gl = *gl_;
  if (gl.program == 0 || glIsProgram(gl.program) != GL_TRUE) {
    gl = GlState{};
    gl.program = build_glsl_program("bump_surface " + id(), kVertexShader, kFragmentShader);
    gl.color = make_texture(GL_RGBA8, GL_RGBA, texture_.width(), texture_.height(), texture_.bytes().data());
    const std::vector<std::uint8_t> normals = encode_normals(*bumps_);
    gl.normals = make_texture(GL_RGB8, GL_RGB, bumps_->width(), bumps_->height(), normals.data());
  }
  if (wet_ != nullptr) {
    wet_->wetness(context.tick, gl.wetness);
    if (gl.wet == 0) {
      gl.wet = make_texture(GL_LUMINANCE8, GL_LUMINANCE, wet_->width(), wet_->height(), gl.wetness.data());
    } else {
      glBindTexture(GL_TEXTURE_2D, gl.wet);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, static_cast<GLsizei>(wet_->width()), static_cast<GLsizei>(wet_->height()),
                      GL_LUMINANCE, GL_UNSIGNED_BYTE, gl.wetness.data());
    }
  }

  const Eigen::Matrix3d to_eye = context.camera.view.topLeftCorner<3, 3>();
  glUseProgram(gl.program);
  uniform_vec3(gl.program, "right_eye", to_eye * plane_.right);
  uniform_vec3(gl.program, "up_eye", to_eye * plane_.up);
  uniform_vec3(gl.program, "normal_eye", to_eye * plane_.normal);
  uniform_vec3(gl.program, "light_eye", to_eye * look_.light_direction);
  uniform_float(gl.program, "ambient", look_.ambient);
  uniform_float(gl.program, "diffuse", look_.diffuse);
  uniform_float(gl.program, "shininess", look_.shininess);
  uniform_float(gl.program, "base_gloss", look_.base_gloss);
  uniform_float(gl.program, "wet_gloss", look_.wet_gloss);
  uniform_float(gl.program, "has_wet", wet_ != nullptr ? 1.0 : 0.0);
  const std::array<std::pair<const char*, GLuint>, 3> samplers{
      {{"color_map", gl.color}, {"normal_map", gl.normals}, {"wet_map", gl.wet}}};
  for (std::size_t unit = 0; unit < samplers.size(); ++unit) {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, samplers[unit].second);
    glUniform1i(glGetUniformLocation(gl.program, samplers[unit].first), static_cast<GLint>(unit));
  }

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glBegin(GL_QUADS);
  const std::array<std::array<double, 2>, 4> corners{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  for (const auto& [s, t] : corners) {
    glTexCoord2d(s, t);
    const Eigen::Vector3d p = plane_.point(s, t);
    glVertex3d(p.x(), p.y(), p.z());
  }
  glEnd();
  glUseProgram(0);
  for (std::size_t unit = samplers.size(); unit-- > 0;) {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, 0);
  }
}

std::unique_ptr<SceneObject> make_bump_surface(const ObjectSpec& spec, const Scene&) {
  JsonReader params(spec.params, spec.path);
  const std::string id = params.string("id");
  const std::string texture_path = params.string("texture", kDefaultTexture);
  const Eigen::Vector2d size(params.positive("width", 1.6), params.positive("height", 1.2));
  const Eigen::Vector3d center = array_vector(params.vec3("center", std::array<double, 3>{0, 0, 0}));
  const double tilt = params.number("tilt_deg", 75);
  if (tilt < 0 || tilt > 90) params.fail("tilt_deg", "must be in [0, 90] (0: floor, 90: wall), got " + std::to_string(tilt));
  const double bump_height = params.number("bump_height", 0.004);
  if (!(bump_height >= 0 && bump_height <= 1)) {
    params.fail("bump_height", "must be in [0, 1] m (the height of white over black), got " + std::to_string(bump_height));
  }
  SurfaceLook look;
  look.light_direction = array_vector(params.vec3("light_direction", std::array<double, 3>{-0.35, 0.75, 0.55}));
  if (!(look.light_direction.norm() > 0)) params.fail("light_direction", "must not be the zero vector");
  look.ambient = params.number("ambient", look.ambient);
  look.diffuse = params.number("diffuse", look.diffuse);
  look.shininess = params.positive("shininess", look.shininess);
  look.base_gloss = params.number("base_gloss", look.base_gloss);
  look.wet_gloss = params.number("wet_gloss", look.wet_gloss);
  for (const auto& [key, value] : {std::pair{"ambient", look.ambient}, {"diffuse", look.diffuse},
                                   {"base_gloss", look.base_gloss}, {"wet_gloss", look.wet_gloss}}) {
    if (!(value >= 0 && value <= 4)) params.fail(key, "must be in [0, 4], got " + std::to_string(value));
  }

  Image texture;
  try {
    texture = read_image(texture_path);
  } catch (const ImageError& e) {
    params.fail("texture", e.what());
  }
  const std::uint32_t resolution = params.integer("resolution", 2, 4096, texture.width());
  params.finish({"type"});
  auto bumps = std::make_shared<const droplet::BumpMap>(
      droplet::BumpMap::from_luminance(texture_luminance(texture), resolution, bump_height, size));
  return std::make_unique<BumpSurface>(id, std::move(texture), std::move(bumps),
                                       droplet::PlaneFrame::tilted(center, size, tilt), look);
}

}  // namespace aquapool::render
