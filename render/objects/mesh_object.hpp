#pragma once
// mesh: a triangle mesh from a file (assimp) or a generated torus, placed, tilted and
// turned about its vertical axis. As loaded it is drawn with one fixed-function
// directional light in its albedo; effects change that through connect():
// curvilinear_smoothing replaces the drawn geometry, image_based_lighting its shading,
// turntable its turn. Scene keys: docs/SCENES.md.

#include <memory>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "render/mesh/torus.hpp"
#include "render/mesh/triangle_mesh.hpp"
#include "render/scene.hpp"
#include "render/scene_object.hpp"

namespace aquapool::render {

inline constexpr std::string_view kMeshType = "mesh";

// How an effect shades a mesh instead of the default light. draw() runs with the
// object's transform on GL_MODELVIEW and depth testing on; `rotation` turns object
// normals into world normals.
class MeshShading {
 public:
  virtual ~MeshShading() = default;
  virtual void draw(const mesh::TriangleMesh& mesh, const Eigen::Matrix3d& rotation, const Color& albedo,
                    const DrawContext& context) const = 0;
};

class MeshObject final : public SceneObject {
 public:
  struct Placement {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double scale = 1.0;
    double tilt_deg = 0.0;  // about x, applied after the turn
    double turn_deg = 0.0;  // about the object's y axis
  };

  MeshObject(std::string id, mesh::TriangleMesh loaded, Placement placement, Color albedo,
             std::optional<mesh::TorusShape> torus);

  const mesh::TriangleMesh& loaded() const { return loaded_; }
  const mesh::TriangleMesh& drawn() const { return drawn_ ? *drawn_ : loaded_; }
  // The analytic shape when the mesh is a generated torus (for contour error).
  const std::optional<mesh::TorusShape>& torus() const { return torus_; }
  const Placement& placement() const { return placement_; }
  const Color& albedo() const { return albedo_; }
  // Object-to-world rotation: the turn about y, then the tilt about x.
  Eigen::Matrix3d rotation() const;

  void set_drawn(mesh::TriangleMesh refined) { drawn_ = std::move(refined); }
  void set_shading(std::shared_ptr<const MeshShading> shading) { shading_ = std::move(shading); }
  void set_turn_deg(double degrees) { placement_.turn_deg = degrees; }

  void draw(const DrawContext& context) const override;

 private:
  mesh::TriangleMesh loaded_;
  std::optional<mesh::TriangleMesh> drawn_;
  Placement placement_;
  Color albedo_;
  std::optional<mesh::TorusShape> torus_;
  std::shared_ptr<const MeshShading> shading_;
};

// Draws the mesh's triangles from client-side arrays: positions, normals, and (when
// given, 3 floats a vertex) colours. Leaves the client arrays disabled.
void draw_triangles(const mesh::TriangleMesh& mesh, const float* colors);

std::unique_ptr<SceneObject> make_mesh_object(const ObjectSpec& spec, const Scene& scene);

}  // namespace aquapool::render
