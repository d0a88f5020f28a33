#include "console/console_room.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <optional>

namespace aquapool::console {
namespace {

using nlohmann::json;
using Vec = std::array<double, 3>;

Vec minus(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec unit(const Vec& a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? Vec{a[0] / n, a[1] / n, a[2] / n} : a;
}

struct Screen {
  Vec centre, across, up, normal;
};

[[noreturn]] void bad(const std::string& source, const std::string& field, const std::string& why) {
  throw RoomConfigError(source + ": '" + field + "' " + why);
}

Vec corner(const json& projector, const char* name, const std::string& source, const std::string& field) {
  const auto it = projector.find(name);
  if (it == projector.end() || !it->is_array() || it->size() != 3 ||
      !std::all_of(it->begin(), it->end(), [](const json& v) { return v.is_number(); })) {
    bad(source, field + "." + name, "must be three numbers");
  }
  return {(*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>()};
}

std::uint32_t dimension(const json& pipe, const char* name, const std::string& source, const std::string& field) {
  const auto it = pipe.find(name);
  if (it == pipe.end() || !it->is_number_integer() || it->get<std::int64_t>() < 1 || it->get<std::int64_t>() > 16384) {
    bad(source, field + "." + name, "must be a whole number of pixels in 1..16384");
  }
  return it->get<std::uint32_t>();
}

// The screen display `i` shows: its pipe's first channel's projector; nullopt when the
// config has no pipes or projectors (the row layout).
std::optional<Screen> screen_of(const json& config, std::size_t i, const std::string& source) {
  if (!config.contains("pipes") || !config.contains("projectors")) return std::nullopt;
  const auto& pipes = config["pipes"];
  const auto& projectors = config["projectors"];
  const std::string pipe_field = "pipes[" + std::to_string(i) + "]";
  if (!pipes.is_array() || i >= pipes.size()) bad(source, pipe_field, "is missing: each display needs a pipe");
  const auto& channels = pipes[i].value("channels", json::array());
  if (!channels.is_array() || channels.empty() || !channels[0].is_object()) {
    bad(source, pipe_field + ".channels", "must list at least one channel");
  }
  const auto projector = channels[0].value("projector", json(0));
  if (!projector.is_number_integer() || projector.get<std::int64_t>() < 0 || !projectors.is_array() ||
      projector.get<std::size_t>() >= projectors.size()) {
    bad(source, pipe_field + ".channels[0].projector", "must name one of the " +
                                                            std::to_string(projectors.size()) + " projectors");
  }
  const std::string field = "projectors[" + std::to_string(projector.get<std::size_t>()) + "]";
  const auto& p = projectors[projector.get<std::size_t>()];
  const Vec ll = corner(p, "lower_left", source, field), lr = corner(p, "lower_right", source, field),
            ul = corner(p, "upper_left", source, field);
  const Vec across = minus(lr, ll), up = minus(ul, ll);
  const Vec centre{ll[0] + (across[0] + up[0]) / 2, ll[1] + (across[1] + up[1]) / 2, ll[2] + (across[2] + up[2]) / 2};
  return Screen{centre, unit(across), unit(up), unit(cross(across, up))};
}

// Each value's rank among the distinct values (within 1 % of their span): grid lines.
std::vector<std::uint32_t> ranks(const std::vector<double>& values, std::uint32_t& count) {
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const double tolerance = 0.01 * (sorted.back() - sorted.front()) + 1e-9;
  std::vector<double> lines{sorted.front()};
  for (const double v : sorted) {
    if (v - lines.back() > tolerance) lines.push_back(v);
  }
  count = static_cast<std::uint32_t>(lines.size());
  std::vector<std::uint32_t> out;
  for (const double v : values) {
    const auto line = std::find_if(lines.begin(), lines.end(), [&](double l) { return std::abs(v - l) <= tolerance; });
    out.push_back(static_cast<std::uint32_t>(line - lines.begin()));
  }
  return out;
}

}  // namespace

ConsoleRoom parse_console_room(const json& config, const std::string& source) {
  if (!config.is_object()) throw RoomConfigError(source + ": not a JSON object");
  if (!config.contains("displays")) bad(source, "displays", "is missing");
  const auto& names = config["displays"];
  if (!names.is_array() || names.empty()) bad(source, "displays", "must list at least one display name");
  ConsoleRoom room;
  room.config = config;
  std::vector<std::optional<Screen>> screens;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string field = "displays[" + std::to_string(i) + "]";
    if (!names[i].is_string() || names[i].get<std::string>().empty()) bad(source, field, "must be a non-empty name");
    ConsoleDisplay display{.name = names[i].get<std::string>()};
    if (std::any_of(room.displays.begin(), room.displays.end(), [&](const auto& d) { return d.name == display.name; })) {
      bad(source, field, "repeats the name '" + display.name + "'");
    }
    if (config.contains("pipes") && config["pipes"].is_array() && i < config["pipes"].size()) {
      const std::string pipe = "pipes[" + std::to_string(i) + "]";
      display.width = dimension(config["pipes"][i], "width", source, pipe);
      display.height = dimension(config["pipes"][i], "height", source, pipe);
    }
    screens.push_back(screen_of(config, i, source));
    room.displays.push_back(display);
  }
  if (!screens.front()) {
    room.columns = static_cast<std::uint32_t>(room.displays.size());
    for (std::uint32_t i = 0; i < room.displays.size(); ++i) room.displays[i].place = {i, 0};
    return room;
  }
  const Screen& first = *screens.front();
  room.plan_view = std::any_of(screens.begin(), screens.end(),
                               [&](const auto& s) { return std::abs(dot(s->normal, first.normal)) < 0.999; });
  std::vector<double> xs, ys;
  for (const auto& s : screens) {
    // From above, -z is far (the top of the page); from the front, up is up.
    xs.push_back(room.plan_view ? s->centre[0] : dot(s->centre, first.across));
    ys.push_back(room.plan_view ? s->centre[2] : -dot(s->centre, first.up));
  }
  const auto columns = ranks(xs, room.columns), rows = ranks(ys, room.rows);
  for (std::size_t i = 0; i < room.displays.size(); ++i) room.displays[i].place = {columns[i], rows[i]};
  return room;
}

ConsoleRoom load_console_room(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw RoomConfigError("cannot read room config " + path.string());
  json config;
  try {
    config = json::parse(in);
  } catch (const json::parse_error& e) {
    throw RoomConfigError(path.string() + ": not JSON: " + e.what());
  }
  return parse_console_room(config, path.string());
}

}  // namespace aquapool::console
