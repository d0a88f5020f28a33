#include "render/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "render/error.hpp"

namespace aquapool::render {

namespace {

std::string describe(const nlohmann::json& value) {
  std::string text = value.dump();
  constexpr std::size_t kMax = 60;
  if (text.size() > kMax) {
    text = text.substr(0, kMax) + "...";
  }
  return text;
}

}  // namespace

JsonReader::JsonReader(const nlohmann::json& value, std::string path) : value_(value), path_(std::move(path)) {
  if (!value_.is_object()) {
    throw SceneError((path_.empty() ? std::string("scene") : path_) + ": must be an object, got " +
                     describe(value_));
  }
}

std::string JsonReader::path_of(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void JsonReader::fail(std::string_view key, const std::string& problem) const {
  throw SceneError(path_of(key) + ": " + problem);
}

bool JsonReader::has(std::string_view key) const { return value_.contains(key); }

const nlohmann::json* JsonReader::find(std::string_view key) {
  read_.emplace(key);
  const auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

std::string JsonReader::string(std::string_view key, std::optional<std::string> fallback) {
  const nlohmann::json* v = find(key);
  if (v == nullptr) {
    if (!fallback) fail(key, "is required (a string)");
    return *fallback;
  }
  if (!v->is_string()) fail(key, "must be a string, got " + describe(*v));
  return v->get<std::string>();
}

double JsonReader::number(std::string_view key, std::optional<double> fallback) {
  const nlohmann::json* v = find(key);
  if (v == nullptr) {
    if (!fallback) fail(key, "is required (a number)");
    return *fallback;
  }
  if (!v->is_number()) fail(key, "must be a number, got " + describe(*v));
  const double d = v->get<double>();
  if (!std::isfinite(d)) fail(key, "must be finite, got " + describe(*v));
  return d;
}

double JsonReader::positive(std::string_view key, std::optional<double> fallback) {
  const double d = number(key, fallback);
  if (d <= 0) {
    std::ostringstream got;
    got << d;
    fail(key, "must be a number > 0, got " + got.str());
  }
  return d;
}

std::uint32_t JsonReader::integer(std::string_view key, std::uint32_t min, std::uint32_t max,
                                  std::optional<std::uint32_t> fallback) {
  const nlohmann::json* v = find(key);
  const std::string range = max == UINT32_MAX ? "≥ " + std::to_string(min)
                                              : "in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (v == nullptr) {
    if (!fallback) fail(key, "is required (an integer " + range + ")");
    return *fallback;
  }
  const bool in_range = v->is_number_integer() && (v->is_number_unsigned() || v->get<std::int64_t>() >= 0) &&
                        v->get<std::uint64_t>() >= min && v->get<std::uint64_t>() <= max;
  if (!in_range) fail(key, "must be an integer " + range + ", got " + describe(*v));
  return static_cast<std::uint32_t>(v->get<std::uint64_t>());
}

std::array<double, 3> JsonReader::vec3(std::string_view key, std::optional<std::array<double, 3>> fallback) {
  const nlohmann::json* v = find(key);
  if (v == nullptr) {
    if (!fallback) fail(key, "is required (an array of 3 numbers)");
    return *fallback;
  }
  const bool ok = v->is_array() && v->size() == 3 &&
                  std::all_of(v->begin(), v->end(), [](const nlohmann::json& c) {
                    return c.is_number() && std::isfinite(c.get<double>());
                  });
  if (!ok) fail(key, "must be an array of 3 finite numbers, got " + describe(*v));
  return {(*v)[0].get<double>(), (*v)[1].get<double>(), (*v)[2].get<double>()};
}

std::array<float, 3> JsonReader::color(std::string_view key, std::optional<std::array<float, 3>> fallback) {
  const nlohmann::json* v = find(key);
  if (v == nullptr) {
    if (!fallback) fail(key, "is required (an [r, g, b] array of numbers in [0, 1])");
    return *fallback;
  }
  const bool ok = v->is_array() && v->size() == 3 &&
                  std::all_of(v->begin(), v->end(), [](const nlohmann::json& c) {
                    return c.is_number() && c.get<double>() >= 0 && c.get<double>() <= 1;
                  });
  if (!ok) fail(key, "must be an [r, g, b] array of numbers in [0, 1], got " + describe(*v));
  return {(*v)[0].get<float>(), (*v)[1].get<float>(), (*v)[2].get<float>()};
}

const nlohmann::json& JsonReader::child(std::string_view key) {
  const nlohmann::json* v = find(key);
  if (v == nullptr) fail(key, "is required");
  return *v;
}

void JsonReader::finish(std::initializer_list<std::string_view> also_known) const {
  for (const auto& [key, unused] : value_.items()) {
    const bool known = read_.contains(key) ||
                       std::find(also_known.begin(), also_known.end(), key) != also_known.end();
    if (!known) {
      std::string names;
      for (const auto& k : read_) names += (names.empty() ? "" : ", ") + k;
      for (const auto k : also_known) names += (names.empty() ? "" : ", ") + std::string(k);
      fail(key, "unknown key (known here: " + names + ")");
    }
  }
}

}  // namespace aquapool::render
