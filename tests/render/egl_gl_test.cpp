// The EGL back end against OSMesa, both on llvmpipe here: the same scene at the same
// tick through aquapool-render --gl osmesa and --gl egl, in separate processes as two
// nodes would be. Flat-shaded scenes come out bit-identical. Where a shader or a point
// sprite decides a pixel, Mesa rasterises a framebuffer object with its y axis the
// other way round from OSMesa's buffer, so a few edge pixels (derivatives, the
// top-left rule) may land differently: bounded here, and measured in docs/RENDER.md.

#include <gtest/gtest.h>

#include <string>

#include <unistd.h>

#include "render/error.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "tests/render/gl_test_support.hpp"
#include "tests/support/process.hpp"

namespace aquapool::render {
namespace {

Image render_with(const std::string& backend, const std::string& scene, const std::string& tick) {
  std::filesystem::create_directories(test::kOutputDir);
  const auto out = test::kOutputDir / ("egl_" + scene + "_" + backend + "_" + std::to_string(::getpid()) + ".png");
  const auto run = aquapool::test::run({AQUAPOOL_RENDER_TOOL, "--scene",
                                        (test::kSourceDir / "scenes" / (scene + ".json")).string(), "--size",
                                        "320x240", "--tick", tick, "--angle", "33", "--gl", backend, "--out",
                                        out.string()});
  if (run.exit_code != 0) throw std::runtime_error("aquapool-render --gl " + backend + " failed: " + run.output);
  Image image = read_png(out);
  std::filesystem::remove(out);
  return image;
}

std::size_t pixels_unlike_the_corner(const Image& image) {
  std::size_t n = 0;
  for (std::uint32_t y = 0; y < image.height(); ++y) {
    for (std::uint32_t x = 0; x < image.width(); ++x) n += image.at(x, y) == image.at(0, 0) ? 0u : 1u;
  }
  return n;
}

TEST(EglGLTest, FlatShadedScenesAreBitIdenticalToOsMesa) {
  for (const std::string scene : {"fan", "snow"}) {
    SCOPED_TRACE(scene);
    const Image osmesa = render_with("osmesa", scene, "40");
    const Image egl = render_with("egl", scene, "40");
    EXPECT_EQ(osmesa.bytes(), egl.bytes());
    EXPECT_GT(pixels_unlike_the_corner(egl), 320u * 240u / 100u) << "a blank frame would compare equal too";
  }
}

TEST(EglGLTest, ShadedScenesDifferFromOsMesaInAFewEdgePixelsAtMost) {
  // Measured: lit-object 9 of 76,800 pixels by 1 level, droplet 95 (point-sprite edges).
  for (const std::string scene : {"lit-object", "droplet"}) {
    SCOPED_TRACE(scene);
    const std::size_t differing = pixel_difference(render_with("osmesa", scene, "50"), render_with("egl", scene, "50"));
    EXPECT_LE(differing, 320u * 240u / 200u) << differing << " pixels differ";
  }
}

TEST(EglGLTest, AContextOfAnImpossibleSizeIsRefusedNamingTheSize) {
  try {
    create_offscreen_context(0, 240, GlBackend::Egl);
    FAIL() << "made a 0x240 EGL context";
  } catch (const ContextError& e) {
    EXPECT_STREQ(e.what(), "EGL context: size 0x240 must be between 1x1 and 16384x16384");
  }
}

TEST(EglGLTest, BackEndNamesRoundTrip) {
  for (const auto backend : {GlBackend::OsMesa, GlBackend::Egl}) {
    EXPECT_EQ(gl_backend_from_name(gl_backend_name(backend)), backend);
  }
  EXPECT_FALSE(gl_backend_from_name("glx"));
}

}  // namespace
}  // namespace aquapool::render
