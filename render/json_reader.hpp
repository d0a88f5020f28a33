#pragma once
// Reads one JSON object of a scene file field by field. Every error is a SceneError
// whose message starts with the JSON path of the bad value
// ("objects[1].blades: must be an integer ≥ 2, got 1"), and finish() rejects keys the
// reader was never asked for, so a misspelt field is an error instead of a default.

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace aquapool::render {

class JsonReader {
 public:
  // Throws SceneError if `value` is not an object.
  JsonReader(const nlohmann::json& value, std::string path);

  const std::string& path() const { return path_; }
  std::string path_of(std::string_view key) const;
  bool has(std::string_view key) const;

  std::string string(std::string_view key, std::optional<std::string> fallback = std::nullopt);
  double number(std::string_view key, std::optional<double> fallback = std::nullopt);
  // A finite number > 0.
  double positive(std::string_view key, std::optional<double> fallback = std::nullopt);
  // An integer in [min, max]; the message states the range.
  std::uint32_t integer(std::string_view key, std::uint32_t min, std::uint32_t max,
                        std::optional<std::uint32_t> fallback = std::nullopt);
  std::array<double, 3> vec3(std::string_view key, std::optional<std::array<double, 3>> fallback = std::nullopt);
  // Three numbers in [0, 1].
  std::array<float, 3> color(std::string_view key, std::optional<std::array<float, 3>> fallback = std::nullopt);
  // The raw value, for arrays of nested objects; throws if absent.
  const nlohmann::json& child(std::string_view key);

  // Throws SceneError naming the first key that no accessor read, and the known keys.
  void finish(std::initializer_list<std::string_view> also_known = {}) const;

  // Throws SceneError "<path>: <problem>".
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;

 private:
  const nlohmann::json* find(std::string_view key);

  const nlohmann::json& value_;
  std::string path_;
  std::set<std::string, std::less<>> read_;
};

}  // namespace aquapool::render
