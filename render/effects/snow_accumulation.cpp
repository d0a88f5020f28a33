#include "render/effects/snow_accumulation.hpp"

#include <GL/gl.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/error.hpp"
#include "render/json_reader.hpp"
#include "render/objects/daylight.hpp"
#include "render/objects/street.hpp"
#include "render/snow/snow_mesh.hpp"

namespace aquapool::render {

namespace {

struct Settings {
  snow::CoverSettings cover;
  snow::NormalMethod normals = snow::NormalMethod::Paired;
  snow::Pattern pattern = snow::Pattern::Paper;
  float preset_depth = 0;
  std::string path;
};

class SnowAccumulationEffect final : public SnowAccumulation {
 public:
  explicit SnowAccumulationEffect(Settings settings) : settings_(std::move(settings)) {}

  void connect(const WorldParts& parts) override {
    streets_ = parts.objects_of_type<Street>();
    if (streets_.empty()) throw SceneError(settings_.path + ": snow_accumulation needs a street object to lie on");
    reset();
    meshes_.resize(field_->cover_count());
    for (std::size_t i = 0; i < meshes_.size(); ++i) {
      const snow::SnowCover& c = field_->cover(i);
      meshes_[i].top_indices = snow::triangulate(c.columns(), c.rows(), settings_.pattern);
    }
  }

  // A fresh field (limits and kerb joins too, not only depths) at the preset depth.
  void reset() override {
    std::vector<std::unique_ptr<snow::SnowCover>> covers;
    std::vector<snow::KerbSpec> kerbs;
    try {
      for (const Street* street : streets_) {
        const std::size_t first = covers.size();
        for (const snow::CoverSpec& spec : street->covers()) {
          covers.push_back(std::make_unique<snow::SnowCover>(spec, settings_.cover));
        }
        for (snow::KerbSpec kerb : street->kerbs()) {
          kerb.low += first;
          kerb.high += first;
          kerbs.push_back(kerb);
        }
      }
      field_ = std::make_unique<snow::SnowField>(std::move(covers), std::move(kerbs));
    } catch (const std::invalid_argument& e) {
      throw SceneError(settings_.path + ": " + e.what());
    }
    field_->fill(settings_.preset_depth);
    for (CoverMesh& m : meshes_) m.built = false;
  }

  snow::SnowField& field() override { return *field_; }

  void step(const SimulationInput&) override {}
  void apply(FrameState&) const override {}

  void draw(const DrawContext&) const override {
    enable_daylight();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    // The snow at depth 0 lies on the surface it covers: pull it forward in depth so
    // it wins the depth test against that surface instead of flickering.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -2.0f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    for (std::size_t i = 0; i < meshes_.size(); ++i) {
      CoverMesh& m = meshes_[i];
      const snow::SnowCover& cover = field_->cover(i);
      if (!m.built || m.version != cover.version()) {
        snow::build_snow_mesh(cover, settings_.normals, settings_.pattern, m.top_indices, m.mesh);
        m.version = cover.version();
        m.built = true;
      }
      glVertexPointer(3, GL_FLOAT, 0, m.mesh.positions.data());
      glNormalPointer(GL_FLOAT, 0, m.mesh.normals.data());
      glColorPointer(4, GL_FLOAT, 0, m.mesh.colors.data());
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.mesh.indices.size()), GL_UNSIGNED_INT,
                     m.mesh.indices.data());
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
  }

 private:
  // The drawn triangles of one cover, rebuilt only when its snow changed.
  struct CoverMesh {
    std::vector<std::uint32_t> top_indices;
    snow::SnowMesh mesh;
    std::uint64_t version = 0;
    bool built = false;
  };
  Settings settings_;
  std::vector<Street*> streets_;
  std::unique_ptr<snow::SnowField> field_;
  mutable std::vector<CoverMesh> meshes_;  // a cache of field_, filled by draw()
};

float depth_in(JsonReader& r, std::string_view key, double fallback, double max) {
  const double v = r.number(key, fallback);
  if (!(v >= 0 && v <= max)) r.fail(key, "must be in [0, " + std::to_string(max) + "] m, got " + std::to_string(v));
  return static_cast<float>(v);
}

}  // namespace

std::unique_ptr<Effect> make_snow_accumulation(const EffectSpec& spec, const Scene&) {
  JsonReader r(spec.params, spec.path);
  Settings s;
  s.path = spec.path;
  s.cover.cell_size = r.positive("cell_size", 0.25);
  if (s.cover.cell_size < 0.01 || s.cover.cell_size > 5) {
    r.fail("cell_size", "must be in [0.01, 5] m, got " + std::to_string(s.cover.cell_size));
  }
  const std::string normals = r.string("normals", "paired");
  const auto method = snow::parse_normal_method(normals);
  if (!method) r.fail("normals", "must be single, paired or faces, got \"" + normals + "\"");
  s.normals = *method;
  const std::string pattern = r.string("pattern", "paper");
  const auto p = snow::parse_pattern(pattern);
  if (!p) r.fail("pattern", "must be uniform, alternating or paper, got \"" + pattern + "\"");
  s.pattern = *p;
  s.cover.max_depth = depth_in(r, "max_depth", 1.0, 10);
  if (s.cover.max_depth <= 0) r.fail("max_depth", "must be > 0");
  s.cover.edge_max_depth = depth_in(r, "edge_max_depth", 0.06, s.cover.max_depth);
  s.preset_depth = depth_in(r, "preset_depth", 0, s.cover.max_depth);
  const double wall = r.number("wall_factor", 1.5);
  if (!(wall >= 1 && wall <= 10)) r.fail("wall_factor", "must be in [1, 10], got " + std::to_string(wall));
  s.cover.wall_factor = static_cast<float>(wall);
  r.finish({"type"});
  return std::make_unique<SnowAccumulationEffect>(std::move(s));
}

}  // namespace aquapool::render
