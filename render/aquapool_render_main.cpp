// aquapool-render: renders one frame of a scene file to a PNG, for people and for
// golden images. The data pool the scene's effects read is given on the command line:
//   aquapool-render --scene scenes/fan.json --size 800x600 --angle 30 --out fan.png

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "render/error.hpp"
#include "render/gl_context.hpp"
#include "render/renderer.hpp"
#include "render/scene_file.hpp"
#include "render/view.hpp"
#include "render/world.hpp"

namespace {

using namespace aquapool;

struct Size {
  std::uint32_t width = 0, height = 0;
};

Size parse_size(const std::string& text) {
  unsigned w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%ux%u%c", &w, &h, &extra) != 2 || w == 0 || h == 0) {
    throw CLI::ValidationError("--size", "expected WIDTHxHEIGHT such as 800x600, got " + text);
  }
  return {w, h};
}

pools::PipeElement make_pipe(const std::string& eye, Size size) {
  if (eye == "mono") return render::single_channel_pipe(size.width, size.height, pools::Eye::Mono);
  if (eye == "left") return render::single_channel_pipe(size.width, size.height, pools::Eye::Left);
  if (eye == "right") return render::single_channel_pipe(size.width, size.height, pools::Eye::Right);
  return render::side_by_side_stereo_pipe(size.width, size.height);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render one frame of an aquapool scene to a PNG"};
  std::string scene_path, size_text = "800x600", out_path, eye = "mono", pool = "fan", gl = "osmesa";
  std::vector<float> angles{0.0f};
  std::uint32_t count = 0;
  std::uint64_t tick = 0;
  app.add_option("--scene", scene_path, "scene file (docs/SCENES.md)")->required()->check(CLI::ExistingFile);
  app.add_option("--size", size_text, "image size WIDTHxHEIGHT")->capture_default_str();
  app.add_option("--angle", angles,
                 "fan angles in degrees: data element i of the pool gets the i-th value; "
                 "the last value repeats for the remaining elements")
      ->expected(1, -1)
      ->capture_default_str();
  app.add_option("--pool", pool, "name of the data pool the angles fill")->capture_default_str();
  app.add_option("--count", count, "replace the count of every fan_grid");
  app.add_option("--tick", tick, "simulation tick")->capture_default_str();
  app.add_option("--eye", eye, "mono, left, right, or stereo (side by side)")
      ->check(CLI::IsMember({"mono", "left", "right", "stereo"}))
      ->capture_default_str();
  app.add_option("--gl", gl, "osmesa | egl (a GPU through EGL's device platform, else Mesa's surfaceless)")
      ->check(CLI::IsMember({"osmesa", "egl"}))
      ->capture_default_str();
  app.add_option("--out", out_path, "PNG to write")->required();
  CLI11_PARSE(app, argc, argv);

  try {
    const Size size = parse_size(size_text);
    render::SceneOptions options;
    if (count != 0) options.grid_count = count;
    render::World world(render::load_scene(scene_path, options));

    render::SimulationInput input;
    input.tick = tick;
    render::DataElements& elements = input.data[pool];
    std::uint32_t needed = static_cast<std::uint32_t>(angles.size());
    for (const auto& fan : world.scene().fans) needed = std::max(needed, fan.data_element + 1);
    for (std::uint32_t i = 0; i < needed; ++i) elements.push_back({angles[std::min<std::size_t>(i, angles.size() - 1)]});
    world.step(input);

    const pools::PipeElement pipe = make_pipe(eye, size);
    // Stereo halves each show half the image, so the window is sized for one half.
    const std::uint32_t channel_width = pipe.channels[0].width;
    const pools::ProjectorElement projector = render::projector_for_view(world.scene().view, channel_width, size.height);
    auto context = render::create_offscreen_context(size.width, size.height, *render::gl_backend_from_name(gl));
    const render::Image image = render::render_frame(*context, world, pipe, {&projector, 1});
    render::write_png(image, out_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aquapool-render: %s\n", e.what());
    return 1;
  }
  return 0;
}
