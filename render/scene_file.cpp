#include "render/scene_file.hpp"

#include <Eigen/Geometry>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "render/error.hpp"
#include "render/json_reader.hpp"

namespace aquapool::render {

namespace {

constexpr std::uint32_t kMinBlades = 2;
constexpr std::uint32_t kMaxBlades = 64;

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string join(const std::vector<std::string>& names) {
  std::string joined;
  for (const auto& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

// The look shared by a fan and a fan_grid.
void read_appearance(JsonReader& r, Fan& fan) {
  fan.scale = r.positive("scale", fan.scale);
  fan.blades = r.integer("blades", kMinBlades, kMaxBlades, fan.blades);
  fan.color = r.color("color", fan.color);
  fan.accent_color = r.color("accent_color", fan.accent_color);
  fan.hub_color = r.color("hub_color", fan.hub_color);
}

class SceneParser {
 public:
  SceneParser(const SceneOptions& options, const EffectRegistry& registry, const ObjectRegistry& objects)
      : options_(options), registry_(registry), objects_(objects) {}

  Scene parse(const nlohmann::json& json) {
    JsonReader top(json, "");
    scene_.name = top.string("name");
    scene_.units = top.string("units", "m");
    if (scene_.units != "m") top.fail("units", "only \"m\" (metres) is supported, got \"" + scene_.units + "\"");
    scene_.background = top.color("background", scene_.background);
    if (top.has("view")) parse_view(top.child("view"));
    parse_objects(top.child("objects"));
    if (top.has("effects")) parse_effects(top.child("effects"));
    top.finish({"view", "effects"});
    if (options_.grid_count && !has_grid_) {
      throw SceneError("SceneOptions.grid_count: scene \"" + scene_.name + "\" has no fan_grid object");
    }
    return std::move(scene_);
  }

 private:
  void parse_view(const nlohmann::json& json) {
    JsonReader r(json, "view");
    View& v = scene_.view;
    v.eye = r.vec3("eye", v.eye);
    v.screen_center = r.vec3("screen_center", v.screen_center);
    v.screen_height = r.positive("screen_height", v.screen_height);
    v.near_plane = r.positive("near", v.near_plane);
    v.far_plane = r.positive("far", v.far_plane);
    r.finish();
    if (v.far_plane <= v.near_plane) r.fail("far", "must be greater than near");
    const Eigen::Vector3d to_eye = Eigen::Vector3d(v.eye.data()) - Eigen::Vector3d(v.screen_center.data());
    if (to_eye.norm() < 1e-6) r.fail("eye", "must differ from screen_center");
    if (to_eye.normalized().cross(Eigen::Vector3d::UnitY()).norm() < 1e-6) {
      r.fail("eye", "must not be straight above or below screen_center (world +y is the screen's up)");
    }
  }

  void parse_objects(const nlohmann::json& objects) {
    if (!objects.is_array()) throw SceneError("objects: must be an array, got " + objects.dump().substr(0, 60));
    for (std::size_t i = 0; i < objects.size(); ++i) {
      JsonReader r(objects[i], indexed("objects", i));
      const std::string type = r.string("type");
      if (type == "fan") {
        parse_fan(r, i);
      } else if (type == "fan_grid") {
        parse_grid(r, i);
      } else if (objects_.contains(type)) {
        // Its factory reads and checks the rest when World builds it; "id" is always set.
        const std::string id = r.string("id", type + std::to_string(i));
        claim_id(r, id);
        ObjectSpec spec{.type = type, .params = objects[i], .path = indexed("objects", i)};
        spec.params["id"] = id;
        scene_.objects.push_back(std::move(spec));
        continue;
      } else {
        r.fail("type", "unknown object type \"" + type + "\" (known: fan, fan_grid" +
                           (objects_.types().empty() ? "" : ", ") + join(objects_.types()) + ")");
      }
      r.finish();
    }
  }

  void claim_id(JsonReader& r, const std::string& id) {
    if (id.empty()) r.fail("id", "must not be empty");
    const auto [it, inserted] = ids_.emplace(id, r.path());
    if (!inserted) r.fail("id", "\"" + id + "\" is already used by " + it->second);
  }

  void add_fan(JsonReader& r, Fan fan) {
    if (scene_.fans.size() >= kMaxFans) {
      throw SceneError(r.path() + ": the scene would have more than " + std::to_string(kMaxFans) + " fans");
    }
    scene_.fans.push_back(std::move(fan));
  }

  void parse_fan(JsonReader& r, std::size_t index) {
    Fan fan;
    fan.id = r.string("id", "fan" + std::to_string(index));
    claim_id(r, fan.id);
    fan.position = r.vec3("position", fan.position);
    read_appearance(r, fan);
    fan.data_element = r.integer("data_element", 0, UINT32_MAX, static_cast<std::uint32_t>(scene_.fans.size()));
    add_fan(r, std::move(fan));
  }

  void parse_grid(JsonReader& r, std::size_t index) {
    has_grid_ = true;
    Fan base;
    base.id = r.string("id", "grid" + std::to_string(index));
    claim_id(r, base.id);
    std::uint32_t count = r.integer("count", 1, kMaxFans);
    if (options_.grid_count) {
      if (*options_.grid_count < 1 || *options_.grid_count > kMaxFans) {
        throw SceneError("SceneOptions.grid_count: must be in [1, " + std::to_string(kMaxFans) + "], got " +
                         std::to_string(*options_.grid_count));
      }
      count = *options_.grid_count;
    }
    const std::uint32_t columns = r.integer("columns", 1, kMaxFans);
    const double spacing = r.positive("spacing");
    const auto origin = r.vec3("origin", std::array<double, 3>{0, 0, 0});
    read_appearance(r, base);
    const std::uint32_t first =
        r.integer("first_data_element", 0, UINT32_MAX, static_cast<std::uint32_t>(scene_.fans.size()));
    if (std::uint64_t{first} + count - 1 > UINT32_MAX) r.fail("first_data_element", "too large for count");
    // Rows fill left to right from the origin (the top-left fan), then downwards, so a
    // smaller count keeps every fan where the full grid has it.
    for (std::uint32_t k = 0; k < count; ++k) {
      Fan fan = base;
      fan.id = base.id + "[" + std::to_string(k) + "]";
      fan.position = {origin[0] + spacing * (k % columns), origin[1] - spacing * (k / columns), origin[2]};
      fan.data_element = first + k;
      add_fan(r, std::move(fan));
    }
  }

  void parse_effects(const nlohmann::json& effects) {
    if (!effects.is_array()) throw SceneError("effects: must be an array, got " + effects.dump().substr(0, 60));
    std::map<std::string, std::string, std::less<>> declared;
    for (std::size_t i = 0; i < effects.size(); ++i) {
      const std::string path = indexed("effects", i);
      JsonReader r(effects[i], path);
      EffectSpec spec{.type = r.string("type"), .params = effects[i], .path = path};
      if (!registry_.contains(spec.type)) r.fail("type", registry_.unknown_type_message(spec.type));
      const auto [it, inserted] = declared.emplace(spec.type, path);
      if (!inserted) r.fail("type", spec.type + " is already declared at " + it->second);
      scene_.effects.push_back(std::move(spec));
    }
  }

  const SceneOptions& options_;
  const EffectRegistry& registry_;
  const ObjectRegistry& objects_;
  Scene scene_;
  std::map<std::string, std::string, std::less<>> ids_;
  bool has_grid_ = false;
};

}  // namespace

Scene parse_scene(const nlohmann::json& json, const SceneOptions& options, const EffectRegistry& registry,
                  const ObjectRegistry& objects) {
  return SceneParser(options, registry, objects).parse(json);
}

Scene load_scene(const std::filesystem::path& path, const SceneOptions& options, const EffectRegistry& registry,
                 const ObjectRegistry& objects) {
  std::ifstream in(path);
  if (!in) throw SceneError(path.string() + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw SceneError(path.string() + ": not valid JSON: " + e.what());
  }
  try {
    return parse_scene(json, options, registry, objects);
  } catch (const SceneError& e) {
    throw SceneError(path.string() + ": " + e.what());
  }
}

}  // namespace aquapool::render
