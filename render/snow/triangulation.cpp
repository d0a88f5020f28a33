#include "render/snow/triangulation.hpp"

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

}  // namespace aquapool::render::snow
