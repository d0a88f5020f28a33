#pragma once
// The three ways §3.1 of the snow paper splits a height matrix into triangles: every
// quad along the same diagonal (figure 2: diagonal lines show), every other quad
// flipped (figure 3: a zigzag shows), and the paper's irregular pattern (figure 4: two
// quads one way, two the other, alternate rows displaced by one quad).

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace aquapool::render::snow {

enum class Pattern { Uniform, Alternating, Paper };

std::string_view pattern_name(Pattern pattern);
std::optional<Pattern> parse_pattern(std::string_view name);  // "uniform", "alternating", "paper"

// Whether quad (column, row) is split along the diagonal from point (column, row) to
// (column + 1, row + 1); otherwise along the other one.
bool splits_on_main_diagonal(Pattern pattern, std::uint32_t column, std::uint32_t row);

// Point indices (row-major, as HeightGrid::index), three per triangle, wound
// counter-clockwise seen from above (+y). A grid with fewer than two points in either
// direction has no triangles.
std::vector<std::uint32_t> triangulate(std::uint32_t columns, std::uint32_t rows, Pattern pattern);

}  // namespace aquapool::render::snow
