#include "bench/coherence/screen_grabber.hpp"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace aquapool::bench::coherence {

namespace {

Display* x(void* display) { return static_cast<Display*>(display); }

}  // namespace

// MIT-SHM: the X server writes the pixels into memory this process shares with it,
// rather than sending megabytes over its socket at every grab.
struct ScreenGrabber::Shm {
  XShmSegmentInfo segment{};
  XImage* image = nullptr;
};

ScreenGrabber::ScreenGrabber(std::uint32_t windows, std::uint32_t width, std::uint32_t height)
    : windows_(windows), width_(width), height_(height) {
  const char* name = std::getenv("DISPLAY");
  display_ = XOpenDisplay(nullptr);
  if (display_ == nullptr) {
    throw std::runtime_error(std::string("screen grab: cannot open the X display (DISPLAY=") + (name ? name : "unset") +
                             "); run under xvfb-run or on an X server");
  }
  const auto screen_width = static_cast<std::uint32_t>(DisplayWidth(x(display_), DefaultScreen(x(display_))));
  const auto screen_height = static_cast<std::uint32_t>(DisplayHeight(x(display_), DefaultScreen(x(display_))));
  if (screen_width < windows * width || screen_height < height) {
    XCloseDisplay(x(display_));
    throw std::runtime_error("screen grab: the X screen is " + std::to_string(screen_width) + "x" +
                             std::to_string(screen_height) + "; " + std::to_string(windows) + " windows of " +
                             std::to_string(width) + "x" + std::to_string(height) + " side by side need " +
                             std::to_string(windows * width) + "x" + std::to_string(height) +
                             " (xvfb-run -s \"-screen 0 " + std::to_string(windows * width) + "x" +
                             std::to_string(height) + "x24\")");
  }
  if (XShmQueryExtension(x(display_))) {
    auto shm = std::make_unique<Shm>();
    Display* d = x(display_);
    const int screen = DefaultScreen(d);
    shm->image = XShmCreateImage(d, DefaultVisual(d, screen), static_cast<unsigned>(DefaultDepth(d, screen)), ZPixmap,
                                 nullptr, &shm->segment, windows * width, height);
    if (shm->image != nullptr) {
      const auto bytes = static_cast<std::size_t>(shm->image->bytes_per_line) * static_cast<std::size_t>(shm->image->height);
      shm->segment.shmid = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
      shm->segment.shmaddr = shm->image->data = static_cast<char*>(shmat(shm->segment.shmid, nullptr, 0));
      shm->segment.readOnly = False;
      XShmAttach(d, &shm->segment);
      XSync(d, False);
      shmctl(shm->segment.shmid, IPC_RMID, nullptr);  // freed once both sides detach
      shm_ = std::move(shm);
    }
  }
}

ScreenGrabber::~ScreenGrabber() {
  if (shm_) {
    XShmDetach(x(display_), &shm_->segment);
    XDestroyImage(shm_->image);
    shmdt(shm_->segment.shmaddr);
  }
  XCloseDisplay(x(display_));
}

std::pair<int, int> ScreenGrabber::position(std::uint32_t window) const {
  return {static_cast<int>(window * width_), 0};
}

std::vector<render::Image> ScreenGrabber::grab() const {
  Display* display = x(display_);
  XImage* image = nullptr;
  if (shm_) {
    if (!XShmGetImage(display, DefaultRootWindow(display), shm_->image, 0, 0, AllPlanes)) {
      throw std::runtime_error("screen grab: XShmGetImage of the root window failed");
    }
    image = shm_->image;
  } else {
    image = XGetImage(display, DefaultRootWindow(display), 0, 0, windows_ * width_, height_, AllPlanes, ZPixmap);
    if (image == nullptr) throw std::runtime_error("screen grab: XGetImage of the root window failed");
  }
  // A 24-bit screen comes as 32-bit little-endian BGRX words: read them straight (the
  // grab must take well under a grab period); anything else through XGetPixel.
  const bool bgrx = image->bits_per_pixel == 32 && image->byte_order == LSBFirst && image->red_mask == 0xff0000 &&
                    image->green_mask == 0x00ff00 && image->blue_mask == 0x0000ff;
  std::vector<render::Image> out;
  for (std::uint32_t w = 0; w < windows_; ++w) {
    render::Image one(width_, height_);
    auto* rgba = one.bytes().data();
    for (std::uint32_t row = 0; row < height_; ++row) {
      const auto* line = reinterpret_cast<const std::uint8_t*>(image->data) + std::size_t{row} * static_cast<std::size_t>(image->bytes_per_line);
      for (std::uint32_t col = 0; col < width_; ++col, rgba += 4) {
        if (bgrx) {
          const std::uint8_t* p = line + std::size_t{w * width_ + col} * 4;
          rgba[0] = p[2];
          rgba[1] = p[1];
          rgba[2] = p[0];
        } else {
          const unsigned long p = XGetPixel(image, static_cast<int>(w * width_ + col), static_cast<int>(row));
          rgba[0] = static_cast<std::uint8_t>((p & image->red_mask) >> 16);
          rgba[1] = static_cast<std::uint8_t>((p & image->green_mask) >> 8);
          rgba[2] = static_cast<std::uint8_t>(p & image->blue_mask);
        }
        rgba[3] = 255;
      }
    }
    out.push_back(std::move(one));
  }
  if (!shm_) XDestroyImage(image);
  return out;
}

}  // namespace aquapool::bench::coherence
