#include "render/object_registry.hpp"

#include "render/objects/bump_surface.hpp"
#include "render/objects/street.hpp"

namespace aquapool::render {

const ObjectRegistry& builtin_objects() {
  static const ObjectRegistry registry = [] {
    ObjectRegistry r("object");
    r.add(std::string(kBumpSurfaceType), make_bump_surface);
    r.add(std::string(kStreetType), make_street);
    return r;
  }();
  return registry;
}

}  // namespace aquapool::render
