#pragma once
// street: the snow paper's model (figures 6–10). A road along x, a pavement raised by
// a kerb on its far side, and two houses behind the pavement with pitched roofs, one
// with its ridge along the street and one with its gable to it. It exposes the four
// rectangles where snow lies (road, pavement, the two roofs) and the kerb joining road
// and pavement, for the snow_accumulation effect; it draws only itself.
//
// Scene entry: {"type": "street", "id": "street", "kerb_height": 0.15}. Units are
// metres, world +y up; the road spans x ∈ [-10, 10], z ∈ [-3, 3].

#include <memory>
#include <string_view>
#include <vector>

#include "render/scene.hpp"
#include "render/scene_object.hpp"
#include "render/snow/cover.hpp"
#include "render/snow/snow_field.hpp"

namespace aquapool::render {

inline constexpr std::string_view kStreetType = "street";

class Street final : public SceneObject {
 public:
  Street(std::string id, double kerb_height);
  void draw(const DrawContext& context) const override;

  // Road, pavement, west roof, east roof, in that order.
  const std::vector<snow::CoverSpec>& covers() const { return covers_; }
  // Road (cover 0) meets pavement (cover 1) at the kerb.
  std::vector<snow::KerbSpec> kerbs() const;
  double kerb_height() const { return kerb_height_; }

 private:
  double kerb_height_;
  std::vector<snow::CoverSpec> covers_;
};

std::unique_ptr<SceneObject> make_street(const ObjectSpec& spec, const Scene& scene);

}  // namespace aquapool::render
