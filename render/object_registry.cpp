#include "render/object_registry.hpp"

#include "render/objects/bump_surface.hpp"
#include "render/objects/mesh_object.hpp"
#include "render/objects/street.hpp"

namespace aquapool::render {

const ObjectRegistry& builtin_objects() {
  static const ObjectRegistry registry = [] {
    ObjectRegistry r("object");
    r.add(std::string(kBumpSurfaceType), make_bump_surface);
    r.add(std::string(kStreetType), make_street);
    r.add(std::string(kMeshType), make_mesh_object);
    return r;
  }();
  return registry;
}

}  // namespace aquapool::render
