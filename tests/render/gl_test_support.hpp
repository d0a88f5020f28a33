#pragma once
// Rendering helpers shared by the GL tests: one frame of a scene at given fan angles,
// through the same path aquapool-render takes.

#include <filesystem>
#include <vector>

#include "render/gl_context.hpp"
#include "render/renderer.hpp"
#include "render/scene_file.hpp"
#include "render/view.hpp"
#include "render/world.hpp"

namespace aquapool::render::test {

inline const std::filesystem::path kSourceDir = AQUAPOOL_SOURCE_DIR;
inline const std::filesystem::path kOutputDir = AQUAPOOL_TEST_OUTPUT_DIR;

// Every data element of pool "fan" holds `angle_deg`.
inline SimulationInput all_fans_at(const Scene& scene, float angle_deg) {
  SimulationInput input;
  DataElements& elements = input.data["fan"];
  for (const Fan& fan : scene.fans) {
    if (elements.size() <= fan.data_element) elements.resize(fan.data_element + 1);
    elements[fan.data_element] = {angle_deg};
  }
  return input;
}

inline Image render_at(OffscreenContext& context, const Scene& scene, float angle_deg, const pools::PipeElement& pipe,
                       const pools::ProjectorElement& projector) {
  World world(scene);
  world.step(all_fans_at(scene, angle_deg));
  return render_frame(context, world, pipe, {&projector, 1});
}

// The scene's default view, one mono channel, width × height.
inline Image render_at(OffscreenContext& context, const Scene& scene, float angle_deg, std::uint32_t width,
                       std::uint32_t height) {
  return render_at(context, scene, angle_deg, single_channel_pipe(width, height),
                   projector_for_view(scene.view, width, height));
}

}  // namespace aquapool::render::test
