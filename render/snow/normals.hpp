#pragma once
// Vertex normals of a height grid by the three methods of §3.2 of the snow paper:
//  single  (a) one cross product of two gradient vectors (right × down) per point;
//  paired  (b) the paper's choice: the average of (right, down) and (left, up) normals,
//              one normal from two gradient vectors where a point lacks a pair (edges
//              and corners);
//  faces   (c) Gouraud's average of the unit normals of every adjacent triangle of a
//              triangulation.
// Every normal is unit length, finite and points up (y > 0) for any finite grid; a
// point with no neighbours to take a gradient from (a 1×1 grid, a 1×N line for (a) and
// (b)) gets straight up.

#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "render/snow/grid.hpp"
#include "render/snow/triangulation.hpp"

namespace aquapool::render::snow {

enum class NormalMethod { Single, Paired, Faces };

std::string_view normal_method_name(NormalMethod method);  // "single", "paired", "faces"
std::optional<NormalMethod> parse_normal_method(std::string_view name);

// `pattern` matters to NormalMethod::Faces only.
std::vector<Eigen::Vector3f> vertex_normals(const HeightGrid& grid, NormalMethod method, Pattern pattern);

}  // namespace aquapool::render::snow
