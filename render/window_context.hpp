#pragma once
// A node's display in a window, or fullscreen on a monitor: an X11 window with a GL
// context (GLFW 3.3), behind the same OffscreenContext interface the renderer draws
// into, plus the swap that puts the drawn frame on the screen. The renderer's frame
// is read back from the back buffer before the swap, so the frame tap holds exactly
// what the window shows.
//
// GLFW rather than SDL2: it does windows, GL contexts and monitors and nothing else
// (no audio, no input layers to keep quiet), and Debian 12 ships 3.3.8.
// Thread safety: none; GLFW wants its calls on the thread that initialised it.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "render/gl_context.hpp"

namespace aquapool::render {

struct WindowOptions {
  std::string title = "aquapool";
  bool fullscreen = false;  // on `monitor` at its current video mode (the size then is the monitor's)
  int monitor = 0;          // index in GLFW's monitor list; 0 is the primary
  bool vsync = true;        // swap interval 1: a swap lands on a vertical blank where the driver honours it
  std::optional<std::pair<int, int>> position;  // the window's top-left on the screen; default: the X server's choice
};

class WindowContext : public OffscreenContext {
 public:
  // Opens the window. Throws ContextError naming what failed: no X display ($DISPLAY),
  // no such monitor, a context the server refuses, an impossible size.
  static std::unique_ptr<WindowContext> open(std::uint32_t width, std::uint32_t height, const WindowOptions& options);
  // Connects to the X server now, so that a node without one says so at start rather
  // than after it waited for the pool server. Throws ContextError as open() does.
  static void connect_display();

  // Shows the frame drawn since the last swap; returns once the swap was issued.
  virtual void swap() = 0;
  // The user closed the window (or the window manager asked it to go).
  virtual bool close_requested() = 0;
  // The X11 window's id, for tools that read the screen (the screen grabber, tests).
  virtual unsigned long x11_window() const = 0;
};

}  // namespace aquapool::render
