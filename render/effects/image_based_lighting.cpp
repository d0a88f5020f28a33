#include "render/effects/image_based_lighting.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "render/effects/ibl_gl.hpp"
#include "render/error.hpp"
#include "render/ibl/error_budget.hpp"
#include "render/ibl/irradiance_cache.hpp"
#include "render/json_reader.hpp"
#include "render/objects/mesh_object.hpp"

namespace aquapool::render {

namespace {

// The background needs no more texels than a frame has pixels across a hemisphere.
constexpr std::uint32_t kMaxBackgroundWidth = 2048;

enum class LightingMode { PerVertex, PerPixel };

class ImageBasedLighting final : public Effect {
 public:
  ImageBasedLighting(std::shared_ptr<const IblLook> look, LightingMode mode)
      : look_(std::move(look)), mode_(mode), background_(look_) {}

  void connect(const WorldParts& parts) override {
    for (MeshObject* mesh : parts.objects_of_type<MeshObject>()) {
      mesh->set_shading(mode_ == LightingMode::PerVertex ? make_per_vertex_shading(look_)
                                                         : make_per_pixel_shading(look_));
    }
  }
  void step(const SimulationInput& input) override { (void)input; }
  void apply(FrameState& state) const override { (void)state; }
  void draw(const DrawContext& context) const override {
    (void)context;
    background_.draw();
  }

 private:
  std::shared_ptr<const IblLook> look_;
  LightingMode mode_;
  PanoramaBackground background_;
};

ibl::Panorama background_of(const std::string& path) {
  ibl::Panorama panorama = ibl::load_panorama(path);
  std::uint32_t factor = 1;
  while (panorama.width / factor > kMaxBackgroundWidth && panorama.height % (factor * 2) == 0) factor *= 2;
  return factor == 1 ? panorama : ibl::downsample(panorama, factor);
}

}  // namespace

std::unique_ptr<Effect> make_image_based_lighting(const EffectSpec& spec, const Scene& scene) {
  (void)scene;
  JsonReader params(spec.params, spec.path);
  const std::string panorama = params.string("panorama");
  ibl::IrradianceSettings settings;
  // A budget picks the method (render/ibl/error_budget.hpp); a method is then not the
  // scene's to state.
  std::optional<double> max_error;
  if (params.has("max_error")) {
    if (params.has("method")) params.fail("max_error", "give either max_error or method, not both");
    max_error = params.number("max_error");
    try {
      ibl::check_budget(*max_error);
    } catch (const ibl::ErrorBudgetError& e) {
      params.fail("max_error", e.what());
    }
  }
  const std::string method = params.string("method", "sh9");
  try {
    settings.method = ibl::parse_method(method);
  } catch (const std::invalid_argument& e) {
    params.fail("method", e.what());
  }
  settings.width = params.integer("map_width", 2, ibl::kMaxIrradianceWidth, settings.width);
  if (settings.width % 2 != 0) params.fail("map_width", "must be even, got " + std::to_string(settings.width));
  settings.downsample = params.integer("downsample", 1, 64, settings.downsample);
  settings.samples = params.integer("samples", 1, ibl::kMaxMonteCarloSamples, settings.samples);
  settings.seed = params.integer("seed", 0, 0xffffffffu, 1);
  settings.max_lights = params.integer("max_lights", 0, ibl::kMaxSourceLights, settings.max_lights);
  const std::string mode_name = params.string("mode", "per_vertex");
  if (mode_name != "per_vertex" && mode_name != "per_pixel") {
    params.fail("mode", "must be \"per_vertex\" or \"per_pixel\", got \"" + mode_name + "\"");
  }
  const double exposure = params.number("exposure", 0.0);
  if (std::abs(exposure) > 30) params.fail("exposure", "must be within ±30 stops, got " + std::to_string(exposure));
  const std::string background = params.string("background", "panorama");
  if (background != "panorama" && background != "none") {
    params.fail("background", "must be \"panorama\" or \"none\", got \"" + background + "\"");
  }
  const std::string cache_dir = params.string("cache_dir", ibl::default_cache_dir().string());
  params.finish({"type"});

  auto look = std::make_shared<IblLook>();
  look->exposure_scale = std::exp2(exposure);
  try {
    look->irradiance = max_error ? ibl::budgeted_irradiance(panorama, settings.width, *max_error, cache_dir).irradiance.map
                                 : ibl::cached_irradiance(panorama, settings, cache_dir).map;
    if (background == "panorama") look->background = background_of(panorama);
  } catch (const ibl::ErrorBudgetError& e) {
    params.fail("max_error", e.what());
  } catch (const ibl::PanoramaError& e) {
    params.fail("panorama", e.what());
  }
  return std::make_unique<ImageBasedLighting>(std::move(look),
                                              mode_name == "per_vertex" ? LightingMode::PerVertex : LightingMode::PerPixel);
}

}  // namespace aquapool::render
