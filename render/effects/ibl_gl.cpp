#include "render/effects/ibl_gl.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <numbers>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "render/error.hpp"
#include "render/ibl/latlong.hpp"
#include "render/ibl/tone_map.hpp"

namespace aquapool::render {

namespace {

GLuint compile(GLenum kind, const std::string& source) {
  const GLuint shader = glCreateShader(kind);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw ContextError(std::string("image_based_lighting: GLSL compile failed: ") + log);
  }
  return shader;
}

GLuint link(const std::string& vertex, const std::string& fragment) {
  const std::string header = "#version 120\n" + std::string(ibl::kGlslLatLongAndToneMap);
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, "#version 120\n" + vertex));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, header + fragment));
  glLinkProgram(program);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    throw ContextError(std::string("image_based_lighting: GLSL link failed: ") + log);
  }
  return program;
}

// Repeat in u so that GL_LINEAR blends across the φ = ±π seam, clamp in v at the poles:
// the same lookup as ibl::sample_bilinear.
GLuint upload_latlong(const ibl::Panorama& map) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F_ARB, static_cast<GLsizei>(map.width), static_cast<GLsizei>(map.height), 0,
               GL_RGB, GL_FLOAT, map.rgb.data());
  if (glGetError() != GL_NO_ERROR) throw ContextError("image_based_lighting: the GL context takes no RGB32F textures");
  return texture;
}

// Binds `map` and the uniforms lookup_latlong and tone_map read.
void bind_latlong(GLuint program, const char* name, GLuint texture, const ibl::Panorama& map, double exposure_scale) {
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glUniform1i(glGetUniformLocation(program, name), 0);
  const Eigen::Vector3f north = ibl::row_mean(map, 0).cast<float>(), south = ibl::row_mean(map, map.height - 1).cast<float>();
  glUniform3f(glGetUniformLocation(program, "north_pole"), north.x(), north.y(), north.z());
  glUniform3f(glGetUniformLocation(program, "south_pole"), south.x(), south.y(), south.z());
  glUniform1f(glGetUniformLocation(program, "map_height"), static_cast<float>(map.height));
  glUniform1f(glGetUniformLocation(program, "exposure_scale"), static_cast<float>(exposure_scale));
}

class PerVertexShading final : public MeshShading {
 public:
  explicit PerVertexShading(std::shared_ptr<const IblLook> look) : look_(std::move(look)) {}

  void draw(const mesh::TriangleMesh& mesh, const Eigen::Matrix3d& rotation, const Color& albedo,
            const DrawContext& context) const override {
    (void)context;
    // Stereo channels and repeated frames of one tick reuse the colours.
    if (&mesh != colored_mesh_ || rotation != colored_rotation_ || colors_.size() != mesh.positions.size() * 3) {
      colors_.resize(mesh.positions.size() * 3);
      const Eigen::Vector3d rho(albedo[0], albedo[1], albedo[2]);
      for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const Eigen::Vector3d e = ibl::sample_bilinear(look_->irradiance, rotation * mesh.normals[i].cast<double>());
        const Eigen::Vector3f c = ibl::tone_map(rho.cwiseProduct(e) / std::numbers::pi, look_->exposure_scale);
        for (int k = 0; k < 3; ++k) colors_[3 * i + static_cast<std::size_t>(k)] = c[k];
      }
      colored_mesh_ = &mesh;
      colored_rotation_ = rotation;
    }
    glDisable(GL_LIGHTING);
    draw_triangles(mesh, colors_.data());
  }

 private:
  std::shared_ptr<const IblLook> look_;
  mutable std::vector<float> colors_;
  mutable const mesh::TriangleMesh* colored_mesh_ = nullptr;
  mutable Eigen::Matrix3d colored_rotation_ = Eigen::Matrix3d::Zero();
};

constexpr const char* kMeshVertexShader = R"(
uniform mat3 rotation;
varying vec3 world_normal;
void main() {
  world_normal = rotation * gl_Normal;
  gl_Position = ftransform();
}
)";

constexpr const char* kMeshFragmentShader = R"(
uniform sampler2D irradiance;
uniform vec3 albedo;
varying vec3 world_normal;
void main() {
  vec3 e = lookup_latlong(irradiance, world_normal);
  gl_FragColor = vec4(tone_map(albedo * e / PI), 1.0);
}
)";

class PerPixelShading final : public MeshShading {
 public:
  explicit PerPixelShading(std::shared_ptr<const IblLook> look) : look_(std::move(look)) {}

  void draw(const mesh::TriangleMesh& mesh, const Eigen::Matrix3d& rotation, const Color& albedo,
            const DrawContext& context) const override {
    (void)context;
    if (program_ == 0) {
      program_ = link(kMeshVertexShader, kMeshFragmentShader);
      texture_ = upload_latlong(look_->irradiance);
    }
    glDisable(GL_LIGHTING);
    glUseProgram(program_);
    bind_latlong(program_, "irradiance", texture_, look_->irradiance, look_->exposure_scale);
    const Eigen::Matrix3f r = rotation.cast<float>();
    glUniformMatrix3fv(glGetUniformLocation(program_, "rotation"), 1, GL_FALSE, r.data());
    glUniform3f(glGetUniformLocation(program_, "albedo"), albedo[0], albedo[1], albedo[2]);
    draw_triangles(mesh, nullptr);
    glUseProgram(0);
  }

 private:
  std::shared_ptr<const IblLook> look_;
  mutable GLuint program_ = 0, texture_ = 0;
};

constexpr const char* kBackgroundVertexShader = R"(
uniform mat4 inverse_view_projection;
varying vec3 direction;
void main() {
  vec4 near = inverse_view_projection * vec4(gl_Vertex.xy, -1.0, 1.0);
  vec4 far = inverse_view_projection * vec4(gl_Vertex.xy, 1.0, 1.0);
  direction = far.xyz / far.w - near.xyz / near.w;
  gl_Position = vec4(gl_Vertex.xy, 0.99999, 1.0);
}
)";

constexpr const char* kBackgroundFragmentShader = R"(
uniform sampler2D panorama;
varying vec3 direction;
void main() {
  gl_FragColor = vec4(tone_map(lookup_latlong(panorama, direction)), 1.0);
}
)";

}  // namespace

std::shared_ptr<const MeshShading> make_per_vertex_shading(std::shared_ptr<const IblLook> look) {
  return std::make_shared<PerVertexShading>(std::move(look));
}

std::shared_ptr<const MeshShading> make_per_pixel_shading(std::shared_ptr<const IblLook> look) {
  return std::make_shared<PerPixelShading>(std::move(look));
}

struct PanoramaBackground::Gl {
  GLuint program = 0, texture = 0;
};

PanoramaBackground::PanoramaBackground(std::shared_ptr<const IblLook> look)
    : look_(std::move(look)), gl_(std::make_unique<Gl>()) {}

PanoramaBackground::~PanoramaBackground() = default;

void PanoramaBackground::draw() const {
  if (!look_->background) return;
  if (gl_->program == 0) {
    gl_->program = link(kBackgroundVertexShader, kBackgroundFragmentShader);
    gl_->texture = upload_latlong(*look_->background);
  }
  Eigen::Matrix4d projection, modelview;
  glGetDoublev(GL_PROJECTION_MATRIX, projection.data());
  glGetDoublev(GL_MODELVIEW_MATRIX, modelview.data());
  const Eigen::Matrix4f inverse = (projection * modelview).inverse().cast<float>();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_FALSE);
  glDisable(GL_LIGHTING);
  glUseProgram(gl_->program);
  bind_latlong(gl_->program, "panorama", gl_->texture, *look_->background, look_->exposure_scale);
  glUniformMatrix4fv(glGetUniformLocation(gl_->program, "inverse_view_projection"), 1, GL_FALSE, inverse.data());
  glBegin(GL_QUADS);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(1, 1);
  glVertex2f(-1, 1);
  glEnd();
  glUseProgram(0);
}

}  // namespace aquapool::render
