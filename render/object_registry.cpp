#include "render/object_registry.hpp"

namespace aquapool::render {

const ObjectRegistry& builtin_objects() {
  static const ObjectRegistry registry = [] {
    ObjectRegistry r("object");
    return r;
  }();
  return registry;
}

}  // namespace aquapool::render
