// Meshes from Debian's assimp-testmodels: a real figure loads, normalized; empty and
// malformed files get an error naming the file.

#include <gtest/gtest.h>

#include <filesystem>

#include "render/mesh/mesh_file.hpp"

namespace aquapool::render::mesh {
namespace {

const std::filesystem::path kModels = "/usr/share/assimp/models";

TEST(MeshFileTest, RealFigureLoadsIntoTheUnitSphereWithUnitNormals) {
  const TriangleMesh mesh = load_mesh(kModels / "Collada/human.zae");
  EXPECT_GT(mesh.triangle_count(), 10000u);
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  float radius = 0;
  for (const auto& p : mesh.positions) radius = std::max(radius, p.norm());
  EXPECT_LE(radius, 1.0f + 1e-5f);
  EXPECT_GT(radius, 0.5f);
  for (const auto& n : mesh.normals) ASSERT_NEAR(n.norm(), 1.0f, 1e-4f);
  for (std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size());
}

TEST(MeshFileTest, EmptyMalformedAndMissingFilesAreErrorsNamingTheFile) {
  for (const char* name : {"invalid/empty.obj", "invalid/malformed.obj", "invalid/empty.ply",
                           "invalid/empty.3ds", "no/such/file.obj"}) {
    const auto path = kModels / name;
    try {
      load_mesh(path);
      ADD_FAILURE() << name << " loaded";
    } catch (const MeshError& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aquapool::render::mesh
