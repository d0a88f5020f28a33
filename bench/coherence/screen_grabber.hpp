#pragma once
// The AQUA paper's set-up: the nodes' windows side by side on one X screen, and a
// grabber that reads the screen at each grab instant, as a camera filming the
// displays would. One XGetImage over all the windows: the X server answers it between
// two requests, so every window is read at the same instant of the server. Through
// MIT-SHM where the server offers it (Xvfb and Xorg do), so a grab takes a few ms.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace aquapool::bench::coherence {

class ScreenGrabber {
 public:
  // Connects to $DISPLAY; throws std::runtime_error naming the display when it cannot,
  // or when the screen is smaller than `windows` windows of width × height side by side.
  ScreenGrabber(std::uint32_t windows, std::uint32_t width, std::uint32_t height);
  ~ScreenGrabber();
  ScreenGrabber(const ScreenGrabber&) = delete;
  ScreenGrabber& operator=(const ScreenGrabber&) = delete;

  // Window i's top-left corner: windows side by side from the screen's left edge.
  std::pair<int, int> position(std::uint32_t window) const;
  // What each window shows now.
  std::vector<render::Image> grab() const;

 private:
  struct Shm;
  void* display_ = nullptr;  // Display*, kept out of this header with Xlib's macros
  std::unique_ptr<Shm> shm_;  // the shared-memory image, where the X server offers MIT-SHM
  std::uint32_t windows_, width_, height_;
};

}  // namespace aquapool::bench::coherence
