#include "render/snow/triangulation.hpp"

#include <cstdint>
#include <vector>

namespace aquapool::render::snow {

std::string_view pattern_name(Pattern pattern) {
  switch (pattern) {
    case Pattern::Uniform: return "uniform";
    case Pattern::Alternating: return "alternating";
    case Pattern::Paper: return "paper";
  }
  return "paper";
}

std::optional<Pattern> parse_pattern(std::string_view name) {
  for (Pattern p : {Pattern::Uniform, Pattern::Alternating, Pattern::Paper}) {
    if (pattern_name(p) == name) return p;
  }
  return std::nullopt;
}

bool splits_on_main_diagonal(Pattern pattern, std::uint32_t column, std::uint32_t row) {
  switch (pattern) {
    case Pattern::Uniform: return true;
    case Pattern::Alternating: return column % 2 == 0;
    case Pattern::Paper: return ((column + row % 2) / 2) % 2 == 0;
  }
  return true;
}

std::vector<std::uint32_t> triangulate(std::uint32_t columns, std::uint32_t rows, Pattern pattern) {
  std::vector<std::uint32_t> indices;
  if (columns < 2 || rows < 2) return indices;
  indices.reserve(static_cast<std::size_t>(columns - 1) * (rows - 1) * 6);
  for (std::uint32_t r = 0; r + 1 < rows; ++r) {
    for (std::uint32_t c = 0; c + 1 < columns; ++c) {
      const std::uint32_t p00 = r * columns + c, p10 = p00 + 1, p01 = p00 + columns, p11 = p01 + 1;
      if (splits_on_main_diagonal(pattern, c, r)) {
        indices.insert(indices.end(), {p00, p01, p11, p00, p11, p10});
      } else {
        indices.insert(indices.end(), {p00, p01, p10, p10, p01, p11});
      }
    }
  }
  return indices;
}

double mean_straight_diagonal_run(std::uint32_t columns, std::uint32_t rows, Pattern pattern) {
  if (columns < 2 || rows < 2) return 0;
  const std::uint32_t quads_x = columns - 1, quads_z = rows - 1;
  // A main diagonal, (c, r) to (c + 1, r + 1), continues straight into quad (c + 1, r + 1)
  // if that one splits alike; the other, (c, r + 1) to (c + 1, r), into (c − 1, r + 1).
  // Each run is walked once from its first quad and its length credited to all its quads.
  std::vector<std::uint32_t> run(static_cast<std::size_t>(quads_x) * quads_z, 0);
  const auto at = [quads_x](std::uint32_t c, std::uint32_t r) { return static_cast<std::size_t>(r) * quads_x + c; };
  for (std::uint32_t r = 0; r < quads_z; ++r) {
    for (std::uint32_t c = 0; c < quads_x; ++c) {
      if (run[at(c, r)] != 0) continue;
      const bool main = splits_on_main_diagonal(pattern, c, r);
      const int step = main ? 1 : -1;
      std::vector<std::size_t> members{at(c, r)};
      for (std::int64_t x = static_cast<std::int64_t>(c) + step, z = r + 1;
           x >= 0 && x < quads_x && z < quads_z &&
           splits_on_main_diagonal(pattern, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(z)) == main;
           x += step, ++z) {
        members.push_back(at(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(z)));
      }
      for (auto m : members) run[m] = static_cast<std::uint32_t>(members.size());
    }
  }
  double sum = 0;
  for (auto length : run) sum += length;
  return sum / static_cast<double>(run.size());
}

}  // namespace aquapool::render::snow
