#pragma once
// Meshes from files through assimp (every format it reads: .ply, .obj, .blend, .dae …).
// All meshes of the file are merged with their node transforms applied, triangulated,
// identical vertices joined and smooth normals generated where the file has none, then
// centred on its bounding box and scaled to fit a unit sphere, so that a scene's
// `scale` means the same for every file.

#include <filesystem>

#include "render/mesh/triangle_mesh.hpp"

namespace aquapool::render::mesh {

inline constexpr std::size_t kMaxMeshTriangles = 2'000'000;

// Throws MeshError naming the file: unreadable, malformed (assimp's message), no
// triangles, more than kMaxMeshTriangles, or non-finite coordinates.
TriangleMesh load_mesh(const std::filesystem::path& path);

// Centres `mesh` on its bounding box and scales it to radius 1. Throws MeshError for a
// mesh whose points all coincide.
void normalize_to_unit_sphere(TriangleMesh& mesh, const std::string& what);

}  // namespace aquapool::render::mesh
