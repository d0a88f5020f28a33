#include "render/mesh/mesh_file.hpp"

#include <cmath>
#include <string>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace aquapool::render::mesh {

namespace {

Eigen::Vector3f to_vector(const aiVector3D& v) { return {v.x, v.y, v.z}; }

// A normal assimp could not make (a degenerate face) becomes the face-free fallback
// +y, so lighting stays finite; such vertices belong to zero-area triangles anyway.
Eigen::Vector3f unit_or_up(const Eigen::Vector3f& n) {
  const float length = n.norm();
  return std::isfinite(length) && length > 1e-12f ? Eigen::Vector3f(n / length) : Eigen::Vector3f::UnitY();
}

}  // namespace

TriangleMesh load_mesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (!std::filesystem::is_regular_file(path)) throw MeshError(name + ": no such mesh file");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                aiProcess_PreTransformVertices | aiProcess_SortByPType | aiProcess_FindInvalidData);
  if (!scene) throw MeshError(name + ": assimp cannot read it: " + importer.GetErrorString());
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !part->HasNormals()) continue;
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      mesh.positions.push_back(to_vector(part->mVertices[v]));
      mesh.normals.push_back(unit_or_up(to_vector(part->mNormals[v])));
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
    }
    if (mesh.triangle_count() > kMaxMeshTriangles) {
      throw MeshError(name + ": more than " + std::to_string(kMaxMeshTriangles) + " triangles");
    }
  }
  if (mesh.indices.empty()) throw MeshError(name + ": contains no triangles");
  for (const auto& p : mesh.positions) {
    if (!p.allFinite()) throw MeshError(name + ": a vertex has a non-finite coordinate");
  }
  normalize_to_unit_sphere(mesh, name);
  return mesh;
}

void normalize_to_unit_sphere(TriangleMesh& mesh, const std::string& what) {
  Eigen::Vector3f low = mesh.positions.front(), high = low;
  for (const auto& p : mesh.positions) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const Eigen::Vector3f centre = (low + high) / 2;
  float radius = 0;
  for (const auto& p : mesh.positions) radius = std::max(radius, (p - centre).norm());
  if (!(radius > 0)) throw MeshError(what + ": all vertices coincide");
  for (auto& p : mesh.positions) p = (p - centre) / radius;
}

}  // namespace aquapool::render::mesh
