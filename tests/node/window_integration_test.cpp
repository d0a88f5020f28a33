// A node in a window on a real X server (Xvfb): the window shows the frame the node's
// tap holds, read back from the X server as a screen grabber would. Skipped, saying
// so, where Debian's xvfb is not installed.

#include <gtest/gtest.h>
#include <unistd.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "client/client.hpp"
#include "node/frame_tap.hpp"
#include "pools/elements.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/process.hpp"
#include "tests/support/server_process.hpp"
#include "tests/support/xvfb.hpp"

namespace aquapool {
namespace {

using namespace std::chrono_literals;

// The pixels of the top-level window named `title`, top row first as RGBA; nullopt
// while there is no such window yet.
std::optional<std::vector<std::uint8_t>> window_pixels(const std::string& display_name, const std::string& title,
                                                       std::uint32_t width, std::uint32_t height) {
  Display* display = XOpenDisplay(display_name.c_str());
  if (display == nullptr) return std::nullopt;
  std::optional<std::vector<std::uint8_t>> pixels;
  Window root = 0, parent = 0, *children = nullptr;
  unsigned count = 0;
  XQueryTree(display, DefaultRootWindow(display), &root, &parent, &children, &count);
  for (unsigned i = 0; i < count && !pixels; ++i) {
    char* name = nullptr;
    if (XFetchName(display, children[i], &name) == 0) continue;
    const bool ours = title == name;
    XFree(name);
    if (!ours) continue;
    XImage* image = XGetImage(display, children[i], 0, 0, width, height, AllPlanes, ZPixmap);
    if (image == nullptr) continue;
    std::vector<std::uint8_t> rgba(std::size_t{width} * height * 4);
    for (std::uint32_t y = 0; y < height; ++y) {
      for (std::uint32_t x = 0; x < width; ++x) {
        const unsigned long p = XGetPixel(image, static_cast<int>(x), static_cast<int>(y));
        std::uint8_t* out = &rgba[(std::size_t{y} * width + x) * 4];
        out[0] = static_cast<std::uint8_t>((p & image->red_mask) >> 16);
        out[1] = static_cast<std::uint8_t>((p & image->green_mask) >> 8);
        out[2] = static_cast<std::uint8_t>(p & image->blue_mask);
        out[3] = 255;
      }
    }
    XDestroyImage(image);
    pixels = std::move(rgba);
  }
  if (children != nullptr) XFree(children);
  XCloseDisplay(display);
  return pixels;
}

// A pool server holding one fan state, held still (every frame a node draws of it is
// the same), and the command line of a window node on `display` that shows it.
class WindowNodeSetUp {
 public:
  WindowNodeSetUp() {
    client::Client writer(test::client_options(server_.port(), "admin", "window-test"));
    const auto fan = writer.allocate("fan", protocol::PoolKind::Data, 1);
    std::vector<float> angle(16, 0.0f);
    angle[0] = 30.0f;
    writer.write_element(fan, 0, pools::encode_floats(angle));
  }

  std::vector<std::string> node_argv(const std::string& display, std::vector<std::string> extra,
                                     const std::string& size = "320x240", const std::string& present = "window") const {
    std::vector<std::string> argv = {"/usr/bin/env", "DISPLAY=" + display, AQUAPOOL_NODE, "--server",
                                     "127.0.0.1:" + std::to_string(server_.port()), "--scene",
                                     AQUAPOOL_SOURCE_DIR "/scenes/fan.json", "--pipe-pool", "", "--size", size,
                                     "--present", present, "--name", "window-node"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
  }

 private:
  test::ServerProcess server_;
};

TEST(WindowIntegrationTest, AWindowNodeShowsTheFrameItsTapHolds) {
  if (!test::Xvfb::installed()) GTEST_SKIP() << test::Xvfb::kMissing;
  test::Xvfb x("640x480x24");
  const WindowNodeSetUp room;
  const std::string tap = node::tap_name(std::to_string(getpid()), "window");
  test::Process node({.argv = room.node_argv(x.display(), {"--tap", tap, "--seconds", "60"})});
  std::optional<node::TappedFrame> tapped;
  std::optional<std::vector<std::uint8_t>> shown;
  const bool same = test::eventually(
      "the window to show the tap's frame of the written state",
      [&] {
        try {
          tapped = node::FrameTapReader(tap).latest();
        } catch (const std::runtime_error&) {
          return false;  // the tap is not there yet
        }
        if (!tapped || tapped->info.version == 0) return false;
        shown = window_pixels(x.display(), "aquapool window-node", tapped->width, tapped->height);
        return shown && *shown == tapped->rgba;
      },
      {.time = 60s, .interval = 50ms});
  ASSERT_TRUE(tapped) << node.output();
  ASSERT_TRUE(shown) << "no window named 'aquapool window-node' on " << x.display() << "\n" << node.output();
  std::size_t differing = 0;
  for (std::size_t i = 0; i < shown->size() && i < tapped->rgba.size(); ++i) differing += (*shown)[i] != tapped->rgba[i];
  EXPECT_TRUE(same) << differing << " of " << shown->size() << " bytes differ";
  // The stamp is when the X server had the swap, after the frame's drawing ended.
  EXPECT_GE(tapped->info.present_time_ns, tapped->info.drawn_at_ns);
  EXPECT_EQ(node.stop(), 0) << node.output();
  // Xvfb offers no GLX_OML_sync_control: the node says how it stamps instead.
  EXPECT_NE(node.output().find("frames are stamped when the X server took the swap"), std::string::npos)
      << node.output();
}

TEST(WindowIntegrationTest, AFullscreenNodeFillsTheScreenWithTheFrameItsTapHolds) {
  if (!test::Xvfb::installed()) GTEST_SKIP() << test::Xvfb::kMissing;
  test::Xvfb x("640x480x24");
  const WindowNodeSetUp room;
  const std::string tap = node::tap_name(std::to_string(getpid()), "fullscreen");
  test::Process node({.argv = room.node_argv(x.display(), {"--tap", tap, "--seconds", "60"}, "640x480", "fullscreen")});
  std::optional<node::TappedFrame> tapped;
  const bool same = test::eventually(
      "the screen to show the tap's frame of the written state",
      [&] {
        try {
          tapped = node::FrameTapReader(tap).latest();
        } catch (const std::runtime_error&) {
          return false;
        }
        if (!tapped || tapped->info.version == 0) return false;
        const auto shown = window_pixels(x.display(), "aquapool window-node", 640, 480);
        return shown && *shown == tapped->rgba;
      },
      {.time = 60s, .interval = 50ms});
  ASSERT_TRUE(tapped) << node.output();
  EXPECT_EQ(tapped->width, 640u);
  EXPECT_EQ(tapped->height, 480u);
  EXPECT_TRUE(same) << node.output();
  EXPECT_EQ(node.stop(), 0) << node.output();
}

// Drawn into a screen of another size, the frame would fill one corner of it.
TEST(WindowIntegrationTest, AFullscreenNodeWhosePipeIsNotTheScreensSizeIsRefused) {
  if (!test::Xvfb::installed()) GTEST_SKIP() << test::Xvfb::kMissing;
  test::Xvfb x("640x480x24");
  const WindowNodeSetUp room;
  test::Process node({.argv = room.node_argv(x.display(), {"--seconds", "60"}, "320x240", "fullscreen")});
  ASSERT_TRUE(test::eventually("the node to exit", [&] { return !node.running(); }, {.time = 60s}));
  EXPECT_NE(node.wait(1s), 0);
  EXPECT_NE(node.output().find("fullscreen: the display's pipe element is 320x240 but monitor 0 shows 640x480"),
            std::string::npos)
      << node.output();
}

TEST(WindowIntegrationTest, ASwapGroupTheXServerDoesNotOfferIsNamedAndTheNodeExitsNonZero) {
  if (!test::Xvfb::installed()) GTEST_SKIP() << test::Xvfb::kMissing;
  test::Xvfb x("640x480x24");
  const WindowNodeSetUp room;
  test::Process node({.argv = room.node_argv(x.display(), {"--swap-group", "1", "--seconds", "60"})});
  ASSERT_TRUE(test::eventually("the node to exit", [&] { return !node.running(); }, {.time = 60s}));
  EXPECT_NE(node.wait(1s), 0);
  EXPECT_NE(node.output().find("--swap-group 1 needs GLX_NV_swap_group, which this X server does not offer"),
            std::string::npos)
      << node.output();
}

TEST(WindowIntegrationTest, ASwapGroupWithoutAWindowIsRefused) {
  const auto run = test::run({AQUAPOOL_NODE, "--scene", AQUAPOOL_SOURCE_DIR "/scenes/fan.json", "--pipe-pool", "",
                              "--swap-group", "2", "--server", "127.0.0.1:1", "--frames", "1"});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("--swap-group 2 needs --present window or fullscreen"), std::string::npos) << run.output;
}

// Said at start, before the node waits for a pool server (there is none here).
TEST(WindowIntegrationTest, AnXServerThatIsNotThereIsNamedAndTheNodeExitsNonZero) {
  const auto run = test::run({"/usr/bin/env", "DISPLAY=:9999", AQUAPOOL_NODE, "--scene",
                              AQUAPOOL_SOURCE_DIR "/scenes/fan.json", "--pipe-pool", "", "--present", "window",
                              "--server", "127.0.0.1:1", "--frames", "1"});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("window: no X display (DISPLAY=:9999)"), std::string::npos) << run.output;
}

TEST(WindowIntegrationTest, ABadPresentIsRefusedNamingTheChoices) {
  const auto run = test::run({AQUAPOOL_NODE, "--scene", AQUAPOOL_SOURCE_DIR "/scenes/fan.json", "--present", "screen"});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("--present"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("offscreen"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace aquapool
