#include "pools/element_json.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <type_traits>

#include "pools/element_fields.hpp"

namespace aquapool::pools {
namespace {

using nlohmann::json;
using protocol::ErrorCode;
using protocol::ProtocolError;

[[noreturn]] void bad_field(const std::string& field, const std::string& why) {
  throw ProtocolError(ErrorCode::InvalidArgument, "field '" + field + "' " + why);
}

float to_float(const json& j, const std::string& field) {
  if (!j.is_number()) bad_field(field, "must be a number, got " + j.dump());
  const double v = j.get<double>();
  if (!std::isfinite(v)) bad_field(field, "must be finite");
  return static_cast<float>(v);
}

template <std::size_t N>
void read_floats(const json& v, const std::string& field, std::array<float, N>& out) {
  if (!v.is_array() || v.size() != N) bad_field(field, "must be an array of " + std::to_string(N) + " numbers");
  for (std::size_t i = 0; i < N; ++i) out[i] = to_float(v[i], field);
}

template <typename Int>
void read_int(const json& v, const std::string& field, Int& out) {
  if (!v.is_number_integer()) bad_field(field, "must be an integer, got " + v.dump());
  // Compare in the widest types so that -1 never becomes 4294967295.
  const bool fits = v.is_number_unsigned()
                        ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<Int>::max())
                        : v.get<std::int64_t>() >= static_cast<std::int64_t>(std::numeric_limits<Int>::min()) &&
                              v.get<std::int64_t>() <= static_cast<std::int64_t>(std::numeric_limits<Int>::max());
  if (!fits) bad_field(field, "is out of range, got " + v.dump());
  out = v.get<Int>();
}

void require_object(const json& j, std::string_view kind) {
  if (!j.is_object()) throw ProtocolError(ErrorCode::InvalidArgument, std::string(kind) + " element must be a JSON object");
}

// The JSON form of each kind of field (pools/element_fields.hpp). `at` is the path of
// the enclosing object ("channels[0]."), so an error names the field in full.
template <typename T, typename M>
void put(json& out, const T& e, const fields::Plain<T, M>& f) {
  out[std::string(f.name)] = e.*f.member;
}
template <typename T, typename M>
void get(const json& j, T& e, const fields::Plain<T, M>& f, const std::string& at) {
  if (!j.contains(f.name)) return;
  const std::string name = at + std::string(f.name);
  const json& v = j.at(f.name);
  if constexpr (std::is_same_v<M, float>) {
    e.*f.member = to_float(v, name);
  } else if constexpr (std::is_integral_v<M>) {
    read_int(v, name, e.*f.member);
  } else {
    read_floats(v, name, e.*f.member);
  }
}

template <typename T>
void put(json& out, const T& e, const fields::EyeOf<T>& f) {
  out[std::string(f.name)] = std::string(fields::kEyeNames[static_cast<std::size_t>(e.*f.member)]);
}
template <typename T>
void get(const json& j, T& e, const fields::EyeOf<T>& f, const std::string& at) {
  if (!j.contains(f.name)) return;
  const json& eye = j.at(f.name);
  for (std::size_t i = 0; i < fields::kEyeNames.size(); ++i) {
    if (eye.is_string() && eye.get<std::string>() == fields::kEyeNames[i]) {
      e.*f.member = static_cast<Eye>(i);
      return;
    }
  }
  bad_field(at + std::string(f.name), "must be \"mono\", \"left\" or \"right\", got " + eye.dump());
}

template <typename T>
void put(json& out, const T& e, const fields::Viewport<T>& f) {
  out[std::string(f.name)] = {e.*f.x, e.*f.y, e.*f.width, e.*f.height};
}
template <typename T>
void get(const json& j, T& e, const fields::Viewport<T>& f, const std::string& at) {
  if (!j.contains(f.name)) return;
  const std::string name = at + std::string(f.name);
  const json& v = j.at(f.name);
  if (!v.is_array() || v.size() != 4) bad_field(name, "must be [x, y, width, height]");
  for (const auto& n : v) {
    // A value built in code (json::array({800, 0, ...})) holds signed integers.
    if (!n.is_number_integer() || (!n.is_number_unsigned() && n.get<std::int64_t>() < 0)) {
      bad_field(name, "must hold non-negative integers");
    }
  }
  std::size_t i = 0;
  for (auto member : {f.x, f.y, f.width, f.height}) read_int(v[i++], name, e.*member);
}

// Declared ahead: put_fields and get_fields reach them for a Counted field.
template <typename T, typename Item, std::size_t N>
void put(json& out, const T& e, const fields::Counted<T, Item, N>& f);
template <typename T, typename Item, std::size_t N>
void get(const json& j, T& e, const fields::Counted<T, Item, N>& f, const std::string& at);

template <typename T>
json put_fields(const T& e) {
  json out = json::object();
  fields::for_each_field<T>([&](const auto& f) { put(out, e, f); });
  return out;
}
template <typename T>
void get_fields(const json& j, T& e, const std::string& at) {
  fields::for_each_field<T>([&](const auto& f) { get(j, e, f, at); });
}

template <typename T, typename Item, std::size_t N>
void put(json& out, const T& e, const fields::Counted<T, Item, N>& f) {
  json items = json::array();
  for (std::uint32_t i = 0; i < e.*f.count; ++i) items.push_back(put_fields((e.*f.items)[i]));
  out[std::string(f.name)] = std::move(items);
}
template <typename T, typename Item, std::size_t N>
void get(const json& j, T& e, const fields::Counted<T, Item, N>& f, const std::string& at) {
  if (!j.contains(f.name)) return;
  const std::string name = at + std::string(f.name);
  const json& items = j.at(f.name);
  if (!items.is_array() || items.size() > N) {
    bad_field(name, "must be an array of at most " + std::to_string(N) + " " + std::string(f.name));
  }
  e.*f.count = static_cast<std::uint32_t>(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string item_at = name + "[" + std::to_string(i) + "]";
    if (!items[i].is_object()) bad_field(item_at, "must be an object");
    get_fields(items[i], (e.*f.items)[i], item_at + ".");
  }
}

template <typename T>
Bytes from_json_over(const json& j, std::span<const std::byte> base, T (*decode)(std::span<const std::byte>)) {
  require_object(j, fields::Description<T>::kName);
  T e = decode(base);
  get_fields(j, e, "");
  return encode(e);
}

}  // namespace

json element_to_json(PoolKind kind, std::span<const std::byte> bytes) {
  switch (kind) {
    case PoolKind::Projector: return put_fields(decode_projector(bytes));
    case PoolKind::Pipe: return put_fields(decode_pipe(bytes));
    case PoolKind::Sensor: return put_fields(decode_sensor(bytes));
    case PoolKind::Data: return decode_floats(bytes);
  }
  return nullptr;
}

Bytes element_from_json(PoolKind kind, const json& j, std::span<const std::byte> base) {
  switch (kind) {
    case PoolKind::Projector: return from_json_over(j, base, &decode_projector);
    case PoolKind::Pipe: return from_json_over(j, base, &decode_pipe);
    case PoolKind::Sensor: return from_json_over(j, base, &decode_sensor);
    case PoolKind::Data: {
      if (!j.is_array()) throw ProtocolError(ErrorCode::InvalidArgument, "data element must be a JSON array of numbers");
      if (j.size() * 4 != base.size()) {
        throw ProtocolError(ErrorCode::WrongElementSize, "data element takes " + std::to_string(base.size() / 4) +
                                                             " floats, got " + std::to_string(j.size()));
      }
      std::vector<float> values;
      for (std::size_t i = 0; i < j.size(); ++i) values.push_back(to_float(j[i], "[" + std::to_string(i) + "]"));
      return encode_floats(values);
    }
  }
  throw ProtocolError(ErrorCode::InvalidArgument, "unknown pool kind");
}

}  // namespace aquapool::pools
