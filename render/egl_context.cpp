// The EGL back end of OffscreenContext: a GL context without a window or a display
// server, drawing into a framebuffer object. Everything EGL-specific is in this file.
//
// The display is the first EGL device that initialises (EGL_EXT_platform_device: a GPU
// node with no X server, on NVIDIA's driver or Mesa's), else Mesa's surfaceless
// platform (llvmpipe here). The renderer's GL calls go through Mesa's shared dispatch
// (libglapi), which follows whichever context is current, OSMesa's or this one's.

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "render/error.hpp"
#include "render/gl_backends.hpp"

namespace aquapool::render {

namespace {

std::string egl_error() {
  const EGLint code = eglGetError();
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04x", static_cast<unsigned>(code));
  return hex;
}

bool has_extension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  const std::string_view all(list);
  for (std::size_t at = 0; (at = all.find(name, at)) != std::string_view::npos; at += name.size()) {
    const bool starts = at == 0 || all[at - 1] == ' ';
    const bool ends = at + name.size() == all.size() || all[at + name.size()] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

template <typename F>
F load(const char* name) {
  // eglGetProcAddress returns a generic function pointer; the cast names its type.
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

struct OpenedDisplay {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;
};

OpenedDisplay open_display() {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const auto get_display = load<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (get_display == nullptr) throw ContextError("EGL context: eglGetPlatformDisplayEXT is not available");
  std::string tried;
  if (has_extension(client_extensions, "EGL_EXT_platform_device")) {
    const auto query_devices = load<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    EGLint count = 0;
    std::vector<EGLDeviceEXT> devices(16);
    if (query_devices != nullptr && query_devices(static_cast<EGLint>(devices.size()), devices.data(), &count)) {
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay display = get_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)], nullptr);
        if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) {
          return {display, "device " + std::to_string(i)};
        }
      }
      tried += std::to_string(count) + " EGL device(s) did not initialise; ";
    }
  }
  if (has_extension(client_extensions, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return {display, "surfaceless"};
    tried += "the surfaceless platform did not initialise (EGL error " + egl_error() + "); ";
  }
  throw ContextError("EGL context: no display: " + tried + "client extensions: " +
                     (client_extensions ? client_extensions : "none"));
}

class EglContext final : public OffscreenContext {
 public:
  EglContext(std::uint32_t width, std::uint32_t height) {
    check_context_size("EGL context", width, height);
    // As for OSMesa: one llvmpipe rasterizer thread keeps frames bit-identical.
    setenv("LP_NUM_THREADS", "1", 0);
    const auto opened = open_display();
    display_ = opened.display;
    const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
    if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
      eglTerminate(display_);
      throw ContextError("EGL context: the " + opened.platform + " display lacks EGL_KHR_surfaceless_context");
    }
    if (eglBindAPI(EGL_OPENGL_API) == EGL_FALSE) {
      eglTerminate(display_);
      throw ContextError("EGL context: desktop OpenGL is not offered (EGL error " + egl_error() + ")");
    }
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display_, config_attributes, &config, 1, &configs) || configs == 0) {
      eglTerminate(display_);
      throw ContextError("EGL context: no OpenGL config on the " + opened.platform + " display");
    }
    // Compatibility GL 2.1, as the OSMesa back end asks: fixed-function calls work, and
    // both back ends rasterise alike.
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 2, EGL_CONTEXT_MINOR_VERSION, 1, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
    if (context_ == EGL_NO_CONTEXT) {
      eglTerminate(display_);
      throw ContextError("EGL context: eglCreateContext failed (EGL error " + egl_error() + ")");
    }
    make_current();
    glGenFramebuffers(1, &framebuffer_);
    glGenRenderbuffers(2, renderbuffers_);
    resize(width, height);
  }

  ~EglContext() override {
    if (eglGetCurrentContext() == context_) {
      glDeleteRenderbuffers(2, renderbuffers_);
      glDeleteFramebuffers(1, &framebuffer_);
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display_, context_);
    // Not eglTerminate: the display is shared by every context of the process.
  }

  void make_current() override {
    if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_FALSE) {
      throw ContextError("EGL context: eglMakeCurrent failed (EGL error " + egl_error() + ")");
    }
    if (framebuffer_ != 0) glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    note_made_current(this);
  }

  void resize(std::uint32_t width, std::uint32_t height) override {
    check_context_size("EGL context", width, height);
    make_current();
    width_ = width;
    height_ = height;
    const auto w = static_cast<GLsizei>(width), h = static_cast<GLsizei>(height);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw ContextError("EGL context: the " + std::to_string(width) + "x" + std::to_string(height) +
                         " framebuffer is incomplete (status " + std::to_string(status) + ")");
    }
    glViewport(0, 0, w, h);
  }

  std::uint32_t width() const override { return width_; }
  std::uint32_t height() const override { return height_; }

  Image read_pixels() override {
    make_current();
    return read_current_framebuffer(width_, height_);
  }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint framebuffer_ = 0;
  GLuint renderbuffers_[2] = {0, 0};  // colour, depth
  std::uint32_t width_ = 0, height_ = 0;
};

}  // namespace

std::unique_ptr<OffscreenContext> create_egl_context(std::uint32_t width, std::uint32_t height) {
  return std::make_unique<EglContext>(width, height);
}

}  // namespace aquapool::render
