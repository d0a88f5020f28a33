#pragma once
// A node's display in a window, or fullscreen on a monitor: an X11 window with a GL
// context (GLFW 3.3), behind the same OffscreenContext interface the renderer draws
// into, plus the swap that puts the drawn frame on the screen. The renderer's frame
// is read back from the back buffer before the swap, so the frame tap holds exactly
// what the window shows.
//
// GLFW rather than SDL2: it does windows, GL contexts and monitors and nothing else
// (no audio, no input layers to keep quiet), and Debian 12 ships 3.3.8.
//
// When a frame was shown: with GLX_OML_sync_control, the vertical blank the swap landed
// on, as the driver read it back; without it, the time the X server had taken the swap
// (an XSync after it), which is when Xvfb and a compositor-less X server put the pixels
// on the screen. Hardware swap groups (GLX_NV_swap_group) are joined on request and
// refused with a clear error where the X server does not offer them.
// Thread safety: none; GLFW wants its calls on the thread that initialised it.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "render/gl_context.hpp"

namespace aquapool::render {

struct WindowOptions {
  std::string title = "aquapool";
  bool fullscreen = false;  // on `monitor` at its current video mode (the size then is the monitor's)
  int monitor = 0;          // index in GLFW's monitor list; 0 is the primary
  bool vsync = true;        // swap interval 1: a swap lands on a vertical blank where the driver honours it
  std::optional<std::pair<int, int>> position;  // the window's top-left on the screen; default: the X server's choice
  unsigned swap_group = 0;  // > 0: join this GLX_NV_swap_group group and its barrier 1
};

// How a window learns when its frame was shown.
enum class PresentStamp { Vblank, ServerSync };
// "at the vertical blank (GLX_OML_sync_control)", "when the X server took the swap".
std::string_view describe(PresentStamp stamp);

class WindowContext : public OffscreenContext {
 public:
  // Opens the window. Throws ContextError naming what failed: no X display ($DISPLAY),
  // no such monitor, a context the server refuses, an impossible size.
  static std::unique_ptr<WindowContext> open(std::uint32_t width, std::uint32_t height, const WindowOptions& options);
  // Connects to the X server now, so that a node without one says so at start rather
  // than after it waited for the pool server. Throws ContextError as open() does.
  static void connect_display();

  // Shows the frame drawn since the last swap; returns when it was shown
  // (CLOCK_MONOTONIC ns, see present_stamp()).
  virtual std::int64_t swap() = 0;
  // Where swap()'s time comes from. Starts as Vblank where GLX_OML_sync_control is
  // offered, and falls back to ServerSync for good if the driver's clock turns out not
  // to be CLOCK_MONOTONIC.
  virtual PresentStamp present_stamp() const = 0;
  // The user closed the window (or the window manager asked it to go).
  virtual bool close_requested() = 0;
  // The X11 window's id, for tools that read the screen (the screen grabber, tests).
  virtual unsigned long x11_window() const = 0;
};

}  // namespace aquapool::render
