#include "render/object_registry.hpp"

#include "render/objects/mesh_object.hpp"

namespace aquapool::render {

const ObjectRegistry& builtin_objects() {
  static const ObjectRegistry registry = [] {
    ObjectRegistry r("object");
    r.add(std::string(kMeshType), make_mesh_object);
    return r;
  }();
  return registry;
}

}  // namespace aquapool::render
