#pragma once
// Scene entry types by name, for effects and for scene objects alike. A scene constructs
// only the entries it declares (World does it through create()); a registered type that
// no scene names is never built.

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "render/error.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

template <class Product>
class TypeRegistry {
 public:
  // Builds a product from its scene entry; throws SceneError prefixed with spec.path for
  // a bad parameter.
  using Factory = std::function<std::unique_ptr<Product>(const TypedSpec& spec, const Scene& scene)>;

  // `kind` names the entries in error messages: "effect", "object".
  explicit TypeRegistry(std::string kind) : kind_(std::move(kind)) {}

  // Throws std::invalid_argument if `type` is already registered.
  void add(std::string type, Factory factory) {
    if (factories_.contains(type)) {
      throw std::invalid_argument("TypeRegistry::add: " + kind_ + " type " + type + " is already registered");
    }
    factories_.emplace(std::move(type), std::move(factory));
  }

  bool contains(std::string_view type) const { return factories_.contains(type); }

  // Sorted, for error messages ("known: fan_rotation, snowfall").
  std::vector<std::string> types() const {
    std::vector<std::string> names;
    for (const auto& [name, factory] : factories_) names.push_back(name);
    return names;
  }

  // "unknown effect type "x" (known: a, b)", for the parser and for create().
  std::string unknown_type_message(std::string_view type) const {
    std::string known;
    for (const auto& name : types()) known += (known.empty() ? "" : ", ") + name;
    return "unknown " + kind_ + " type \"" + std::string(type) + "\" (known: " + known + ")";
  }

  // Throws SceneError naming the known types if spec.type is not registered.
  std::unique_ptr<Product> create(const TypedSpec& spec, const Scene& scene) const {
    const auto it = factories_.find(spec.type);
    if (it == factories_.end()) throw SceneError(spec.path + ".type: " + unknown_type_message(spec.type));
    return it->second(spec, scene);
  }

 private:
  std::string kind_;
  std::map<std::string, Factory, std::less<>> factories_;
};

}  // namespace aquapool::render
