#include "render/effects/ibl_gl.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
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
  gl_Position = vec4(gl_Vertex.xyz, 1.0);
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

namespace {

// A camera and viewport, as the background shader sees them.
struct BackgroundView {
  Eigen::Matrix4f inverse_view_projection;
  std::array<GLint, 4> viewport{};
  bool operator==(const BackgroundView& other) const {
    return viewport == other.viewport && inverse_view_projection == other.inverse_view_projection;
  }
};

BackgroundView current_view() {
  Eigen::Matrix4d projection, modelview;
  glGetDoublev(GL_PROJECTION_MATRIX, projection.data());
  glGetDoublev(GL_MODELVIEW_MATRIX, modelview.data());
  BackgroundView view{(projection * modelview).inverse().cast<float>(), {}};
  glGetIntegerv(GL_VIEWPORT, view.viewport.data());
  return view;
}

// The full-viewport quad at the depth both ways of drawing the background use.
void draw_far_quad(bool textured) {
  constexpr float kFar = 0.99999f;
  glBegin(GL_QUADS);
  if (textured) glTexCoord2f(0, 0);
  glVertex3f(-1, -1, kFar);
  if (textured) glTexCoord2f(1, 0);
  glVertex3f(1, -1, kFar);
  if (textured) glTexCoord2f(1, 1);
  glVertex3f(1, 1, kFar);
  if (textured) glTexCoord2f(0, 1);
  glVertex3f(-1, 1, kFar);
  glEnd();
}

}  // namespace

struct PanoramaBackground::Gl {
  GLuint program = 0, texture = 0, framebuffer = 0;
  struct Cached {
    BackgroundView view;
    GLuint texture = 0;
  };
  std::vector<Cached> cached;  // oldest first

  void shade(const BackgroundView& view, const IblLook& look) const {
    glUseProgram(program);
    bind_latlong(program, "panorama", texture, *look.background, look.exposure_scale);
    glUniformMatrix4fv(glGetUniformLocation(program, "inverse_view_projection"), 1, GL_FALSE,
                       view.inverse_view_projection.data());
    draw_far_quad(/*textured=*/false);
    glUseProgram(0);
  }

  // Renders the view's background into a new texture of the viewport's size; 0 where
  // the context cannot (no complete framebuffer), and the caller shades into the frame
  // instead.
  GLuint render_to_texture(const BackgroundView& view, const IblLook& look) {
    const GLsizei w = view.viewport[2], h = view.viewport[3];
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    GLuint target = 0;
    glGenTextures(1, &target);
    glBindTexture(GL_TEXTURE_2D, target);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    if (framebuffer == 0) glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target, 0);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (complete) {
      glViewport(0, 0, w, h);
      glDisable(GL_DEPTH_TEST);
      shade(view, look);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    glViewport(view.viewport[0], view.viewport[1], w, h);
    if (!complete) {
      glDeleteTextures(1, &target);
      return 0;
    }
    return target;
  }

  void copy(GLuint cached_texture) const {
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, cached_texture);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    draw_far_quad(/*textured=*/true);
    glDisable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
  }
};

PanoramaBackground::PanoramaBackground(std::shared_ptr<const IblLook> look)
    : look_(std::move(look)), gl_(std::make_unique<Gl>()) {}

PanoramaBackground::~PanoramaBackground() = default;

void PanoramaBackground::draw() const {
  if (!look_->background) return;
  Gl& gl = *gl_;
  if (gl.program == 0) {
    gl.program = link(kBackgroundVertexShader, kBackgroundFragmentShader);
    gl.texture = upload_latlong(*look_->background);
  }
  const BackgroundView view = current_view();
  const auto cached = std::find_if(gl.cached.begin(), gl.cached.end(), [&](const Gl::Cached& c) { return c.view == view; });
  GLuint texture = cached != gl.cached.end() ? cached->texture : 0;
  if (texture == 0) {
    texture = gl.render_to_texture(view, *look_);
    if (texture != 0) {
      if (gl.cached.size() == kCachedBackgroundViews) {
        glDeleteTextures(1, &gl.cached.front().texture);
        gl.cached.erase(gl.cached.begin());
      }
      gl.cached.push_back({view, texture});
    }
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_FALSE);
  glDisable(GL_LIGHTING);
  if (texture != 0) {
    gl.copy(texture);
  } else {
    gl.shade(view, *look_);
  }
}

}  // namespace aquapool::render
