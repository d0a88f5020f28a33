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

// The straight-line artefact of a pattern (figure 2): quads split along collinear
// diagonals make one straight crease that the eye follows in the shading. For every
// quad, the number of quads in the straight run of diagonals through its own; the mean
// over quads. Uniform on a square grid of n quads gives Σ L² / Σ L over its diagonal
// lines of lengths 1..n; a pattern whose neighbours along a diagonal never split alike
// gives 1. Alternating's zigzag (figure 3) is no straight run and scores 1: this counts
// straight creases only. 0 for a grid without quads.
double mean_straight_diagonal_run(std::uint32_t columns, std::uint32_t rows, Pattern pattern);

}  // namespace aquapool::render::snow
