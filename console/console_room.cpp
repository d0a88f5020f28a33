#include "console/console_room.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace aquapool::console {
namespace {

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
Vec vec(const pools::Vec3& v) { return {v[0], v[1], v[2]}; }

struct Screen {
  Vec centre, across, up, normal;
};

// The screen a display's pipe shows: its first channel's projector. The room's parse
// has checked that the channel and the projector are there.
Screen screen_of(const room::RoomConfig& room, const pools::PipeElement& pipe) {
  const auto& projector = room.projectors.at(pipe.channels.at(0).projector);
  const Vec ll = vec(projector.lower_left), lr = vec(projector.lower_right), ul = vec(projector.upper_left);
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

ConsoleRoom layout_console_room(const room::RoomConfig& room) {
  ConsoleRoom layout;
  std::vector<Screen> screens;
  for (const auto& display : room.displays) {
    const auto& pipe = room.pipes.at(display.pipe);
    layout.displays.push_back({.name = display.name, .width = pipe.width, .height = pipe.height});
    screens.push_back(screen_of(room, pipe));
  }
  if (screens.empty()) return layout;
  const Screen& first = screens.front();
  layout.plan_view = std::any_of(screens.begin(), screens.end(),
                                 [&](const Screen& s) { return std::abs(dot(s.normal, first.normal)) < 0.999; });
  std::vector<double> xs, ys;
  for (const auto& s : screens) {
    // From above, -z is far (the top of the page); from the front, up is up.
    xs.push_back(layout.plan_view ? s.centre[0] : dot(s.centre, first.across));
    ys.push_back(layout.plan_view ? s.centre[2] : -dot(s.centre, first.up));
  }
  const auto columns = ranks(xs, layout.columns), rows = ranks(ys, layout.rows);
  for (std::size_t i = 0; i < layout.displays.size(); ++i) layout.displays[i].place = {columns[i], rows[i]};
  return layout;
}

ConsoleRoom load_console_room(const std::filesystem::path& path) {
  auto loaded = room::load_room_file(path);
  auto layout = layout_console_room(loaded.config);
  layout.config = std::move(loaded.written);
  return layout;
}

}  // namespace aquapool::console
