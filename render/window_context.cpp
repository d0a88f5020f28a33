// The GLFW back end of WindowContext: everything GLFW-specific is in this file.

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <GL/gl.h>
#include <GL/glx.h>
#include <GL/glxext.h>

#include <algorithm>
#include <chrono>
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

std::int64_t monotonic_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// A GLX extension function, through GLFW's loader (glXGetProcAddressARB of the libGL
// it opened), so that this library links no libGL of its own beside OSMesa's.
template <typename Function>
Function glx_function(const char* name) {
  return reinterpret_cast<Function>(glfwGetProcAddress(name));
}

// Joins `group` and binds it to barrier 1, as NVIDIA's Quadro Sync documentation
// describes for one frame-locked wall. Throws ContextError naming what the X server
// lacks.
void join_swap_group(Display* display, GLXDrawable drawable, unsigned group) {
  const std::string what = "window: --swap-group " + std::to_string(group);
  if (glfwExtensionSupported("GLX_NV_swap_group") == GLFW_FALSE) {
    throw ContextError(what + " needs GLX_NV_swap_group, which this X server does not offer (NVIDIA Quadro/RTX "
                       "with a Sync board); run without it to synchronise by the barrier alone");
  }
  const auto query_max = glx_function<PFNGLXQUERYMAXSWAPGROUPSNVPROC>("glXQueryMaxSwapGroupsNV");
  const auto join = glx_function<PFNGLXJOINSWAPGROUPNVPROC>("glXJoinSwapGroupNV");
  const auto bind = glx_function<PFNGLXBINDSWAPBARRIERNVPROC>("glXBindSwapBarrierNV");
  if (!query_max || !join || !bind) throw ContextError(what + ": GLX_NV_swap_group is offered but its functions are not");
  GLuint max_groups = 0, max_barriers = 0;
  if (query_max(display, DefaultScreen(display), &max_groups, &max_barriers) == False || group > max_groups) {
    throw ContextError(what + ": this X server has " + std::to_string(max_groups) + " swap group(s)");
  }
  if (join(display, drawable, group) == False) throw ContextError(what + ": glXJoinSwapGroupNV refused the window");
  if (max_barriers > 0 && bind(display, group, 1) == False) {
    throw ContextError(what + ": glXBindSwapBarrierNV refused barrier 1");
  }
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
      // The display's pipe element says how many pixels it has: drawn into a screen of
      // another size, the frame would fill a corner of it (or be cut off).
      if (static_cast<std::uint32_t>(mode->width) != width || static_cast<std::uint32_t>(mode->height) != height) {
        throw size_mismatch(width, height, mode->width, mode->height, options.monitor);
      }
      fullscreen_ = true;
      monitor_ = options.monitor;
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
    display_ = glfwGetX11Display();
    if (options.swap_group > 0) join_swap_group(display_, glfwGetX11Window(window_), options.swap_group);
    if (glfwExtensionSupported("GLX_OML_sync_control") == GLFW_TRUE) {
      wait_for_sbc_ = glx_function<PFNGLXWAITFORSBCOMLPROC>("glXWaitForSbcOML");
    }
  }

  ~GlfwWindow() override {
    if (glfwGetCurrentContext() == window_) glfwMakeContextCurrent(nullptr);
    if (last_made_current() == this) note_made_current(nullptr);
    glfwDestroyWindow(window_);
  }

  void make_current() override {
    // Bound already: a node's every frame. Another context bound since (a process
    // drawing with OSMesa too): released first, or GLVND, which OSMesa bypasses, would
    // take the window's context for the current one and skip the rebinding.
    if (last_made_current() == this) return;
    glfwMakeContextCurrent(nullptr);
    glfwMakeContextCurrent(window_);
    if (glfwGetCurrentContext() != window_) throw ContextError("window: cannot make its context current: " + glfw_error());
    note_made_current(this);
  }

  void resize(std::uint32_t width, std::uint32_t height) override {
    check_context_size("window", width, height);
    if (fullscreen_ && (width != width_ || height != height_)) {
      throw size_mismatch(width, height, static_cast<int>(width_), static_cast<int>(height_), monitor_);
    }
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

  std::int64_t swap() override {
    const std::int64_t before = monotonic_now_ns();
    glfwSwapBuffers(window_);
    std::int64_t shown = 0;
    if (wait_for_sbc_) shown = vblank_of_last_swap(before);
    if (shown == 0) {
      XSync(display_, False);  // the server has drawn the swapped pixels once it answers
      shown = monotonic_now_ns();
    }
    glfwPollEvents();  // keeps the window answering the X server
    return shown;
  }

  PresentStamp present_stamp() const override {
    return wait_for_sbc_ ? PresentStamp::Vblank : PresentStamp::ServerSync;
  }

  bool close_requested() override { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

  unsigned long x11_window() const override { return glfwGetX11Window(window_); }

 private:
  // The UST of the swap just issued, in ns, once it completed; 0 (and no more OML) if
  // the driver's UST is not CLOCK_MONOTONIC in microseconds, as the OML spec leaves
  // open and Mesa and NVIDIA's drivers use: a stamp before the swap was asked for or
  // after now cannot be the vertical blank it landed on.
  std::int64_t vblank_of_last_swap(std::int64_t asked_at) {
    std::int64_t ust = 0, msc = 0, sbc = 0;
    if (wait_for_sbc_(display_, glfwGetX11Window(window_), 0, &ust, &msc, &sbc) == False) return 0;
    const std::int64_t shown = ust * 1000;
    if (shown + 1'000'000 < asked_at || shown > monotonic_now_ns()) {
      wait_for_sbc_ = nullptr;
      return 0;
    }
    return std::max(shown, asked_at);
  }

  static ContextError size_mismatch(std::uint32_t width, std::uint32_t height, int screen_width, int screen_height,
                                    int monitor) {
    return ContextError("fullscreen: the display's pipe element is " + std::to_string(width) + "x" +
                        std::to_string(height) + " but monitor " + std::to_string(monitor) + " shows " +
                        std::to_string(screen_width) + "x" + std::to_string(screen_height) +
                        "; give the pipe element the monitor's size, or use --present window");
  }

  GLFWwindow* window_ = nullptr;
  bool fullscreen_ = false;
  int monitor_ = 0;
  Display* display_ = nullptr;
  PFNGLXWAITFORSBCOMLPROC wait_for_sbc_ = nullptr;
  std::uint32_t width_ = 0, height_ = 0;
};

}  // namespace

std::string_view describe(PresentStamp stamp) {
  return stamp == PresentStamp::Vblank ? "at the vertical blank (GLX_OML_sync_control)"
                                       : "when the X server took the swap (no GLX_OML_sync_control)";
}

void WindowContext::connect_display() { init_glfw(); }

std::unique_ptr<WindowContext> WindowContext::open(std::uint32_t width, std::uint32_t height,
                                                   const WindowOptions& options) {
  return std::make_unique<GlfwWindow>(width, height, options);
}

}  // namespace aquapool::render
