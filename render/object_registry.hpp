#pragma once
// The scene object types aquapool ships besides fans (which the scene parser expands
// itself, since fan grids are what the coherence benchmark sweeps).

#include "render/scene_object.hpp"
#include "render/type_registry.hpp"

namespace aquapool::render {

using ObjectRegistry = TypeRegistry<SceneObject>;
using ObjectFactory = ObjectRegistry::Factory;

// The geometry of the simulation scenes.
const ObjectRegistry& builtin_objects();

}  // namespace aquapool::render
