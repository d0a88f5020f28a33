// The GLFW back end of WindowContext: everything GLFW-specific is in this file.

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <GL/gl.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "render/error.hpp"
#include "render/gl_backends.hpp"
#include "render/window_context.hpp"

namespace aquapool::render {

namespace {

std::string glfw_error() {
  const char* text = nullptr;
  const int code = glfwGetError(&text);
  return code == GLFW_NO_ERROR ? std::string("no GLFW error") : std::string(text ? text : "unknown GLFW error");
}

// GLFW is initialised once per process, on the first window, and never terminated:
// a node has one window for its life.
void init_glfw() {
  static const bool initialised = [] {
    glfwInitHint(GLFW_JOYSTICK_HAT_BUTTONS, GLFW_FALSE);
    if (glfwInit() == GLFW_FALSE) {
      const char* display = std::getenv("DISPLAY");
      throw ContextError("window: no X display (DISPLAY=" + std::string(display ? display : "unset") +
                         "): " + glfw_error());
    }
    return true;
  }();
  (void)initialised;
}

class GlfwWindow final : public WindowContext {
 public:
  GlfwWindow(std::uint32_t width, std::uint32_t height, const WindowOptions& options) {
    check_context_size("window", width, height);
    setenv("LP_NUM_THREADS", "1", 0);  // as the off-screen back ends: bit-identical frames on llvmpipe
    init_glfw();
    GLFWmonitor* monitor = nullptr;
    if (options.fullscreen) {
      int count = 0;
      GLFWmonitor** monitors = glfwGetMonitors(&count);
      if (options.monitor < 0 || options.monitor >= count) {
        throw ContextError("window: no monitor " + std::to_string(options.monitor) + " (the X server has " +
                           std::to_string(count) + ")");
      }
      monitor = monitors[options.monitor];
      const GLFWvidmode* mode = glfwGetVideoMode(monitor);
      width = static_cast<std::uint32_t>(mode->width);
      height = static_cast<std::uint32_t>(mode->height);
    }
    glfwDefaultWindowHints();
    // Compatibility GL 2.1, as the off-screen back ends ask.
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_RED_BITS, 8);
    glfwWindowHint(GLFW_GREEN_BITS, 8);
    glfwWindowHint(GLFW_BLUE_BITS, 8);
    glfwWindowHint(GLFW_ALPHA_BITS, 8);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    // Hidden until placed, so that it never shows where the X server first put it.
    glfwWindowHint(GLFW_VISIBLE, options.position && !options.fullscreen ? GLFW_FALSE : GLFW_TRUE);
    window_ = glfwCreateWindow(static_cast<int>(width), static_cast<int>(height), options.title.c_str(), monitor,
                               nullptr);
    if (window_ == nullptr) {
      throw ContextError("window: the X server refused a " + std::to_string(width) + "x" + std::to_string(height) +
                         " window with a GL 2.1 context (RGBA8, depth 24): " + glfw_error());
    }
    if (options.position && !options.fullscreen) {
      glfwSetWindowPos(window_, options.position->first, options.position->second);
      glfwShowWindow(window_);
    }
    width_ = width;
    height_ = height;
    make_current();
    glfwSwapInterval(options.vsync ? 1 : 0);
  }

  ~GlfwWindow() override {
    if (glfwGetCurrentContext() == window_) glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(window_);
  }

  void make_current() override {
    glfwMakeContextCurrent(window_);
    if (glfwGetCurrentContext() != window_) throw ContextError("window: cannot make its context current: " + glfw_error());
  }

  void resize(std::uint32_t width, std::uint32_t height) override {
    check_context_size("window", width, height);
    if (width != width_ || height != height_) {
      glfwSetWindowSize(window_, static_cast<int>(width), static_cast<int>(height));
      // The X server may take a moment, or refuse: draw into what the window now is.
      glfwPollEvents();
      int w = 0, h = 0;
      glfwGetFramebufferSize(window_, &w, &h);
      width_ = static_cast<std::uint32_t>(std::max(w, 1));
      height_ = static_cast<std::uint32_t>(std::max(h, 1));
    }
    make_current();
  }

  std::uint32_t width() const override { return width_; }
  std::uint32_t height() const override { return height_; }

  Image read_pixels() override {
    make_current();
    glReadBuffer(GL_BACK);  // the frame about to be swapped
    return read_current_framebuffer(width_, height_);
  }

  void swap() override {
    glfwSwapBuffers(window_);
    glfwPollEvents();  // keeps the window answering the X server
  }

  bool close_requested() override { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

  unsigned long x11_window() const override { return glfwGetX11Window(window_); }

 private:
  GLFWwindow* window_ = nullptr;
  std::uint32_t width_ = 0, height_ = 0;
};

}  // namespace

void WindowContext::connect_display() { init_glfw(); }

std::unique_ptr<WindowContext> WindowContext::open(std::uint32_t width, std::uint32_t height,
                                                   const WindowOptions& options) {
  return std::make_unique<GlfwWindow>(width, height, options);
}

}  // namespace aquapool::render
