#include "render/effects/curvilinear_smoothing.hpp"

#include "render/error.hpp"
#include "render/json_reader.hpp"
#include "render/mesh/curvilinear.hpp"
#include "render/objects/mesh_object.hpp"

namespace aquapool::render {

namespace {

class CurvilinearSmoothing final : public Effect {
 public:
  CurvilinearSmoothing(std::uint32_t level, std::string path) : level_(level), path_(std::move(path)) {}

  void connect(const WorldParts& parts) override {
    const auto meshes = parts.objects_of_type<MeshObject>();
    if (meshes.empty()) throw SceneError(path_ + ": curvilinear_smoothing needs a mesh object in the scene");
    for (MeshObject* mesh : meshes) {
      try {
        mesh->set_drawn(mesh::subdivide_curvilinear(mesh->loaded(), level_));
      } catch (const mesh::MeshError& e) {
        throw SceneError(path_ + ".level: " + e.what());
      }
    }
  }
  void step(const SimulationInput& input) override { (void)input; }
  void apply(FrameState& state) const override { (void)state; }

 private:
  std::uint32_t level_;
  std::string path_;
};

}  // namespace

std::unique_ptr<Effect> make_curvilinear_smoothing(const EffectSpec& spec, const Scene& scene) {
  (void)scene;
  JsonReader params(spec.params, spec.path);
  const std::uint32_t level = params.integer("level", 0, mesh::kMaxCurvilinearLevel, 2);
  params.finish({"type"});
  return std::make_unique<CurvilinearSmoothing>(level, spec.path);
}

}  // namespace aquapool::render
