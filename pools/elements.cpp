#include "pools/elements.hpp"

#include <initializer_list>
#include <type_traits>

#include "pools/element_fields.hpp"
#include "protocol/byte_io.hpp"

namespace aquapool::pools {
namespace {

using protocol::ByteReader;
using protocol::ByteWriter;
using protocol::ErrorCode;
using protocol::ProtocolError;

void require_size(std::span<const std::byte> bytes, std::uint32_t expected, std::string_view kind) {
  if (bytes.size() != expected) {
    throw ProtocolError(ErrorCode::WrongElementSize, std::string(kind) + " element is " +
                                                         std::to_string(bytes.size()) + " bytes, expected " +
                                                         std::to_string(expected));
  }
}

// The binary form of each kind of field (pools/element_fields.hpp).
template <typename T, typename M>
void put(ByteWriter& w, const T& e, const fields::Plain<T, M>& f) {
  if constexpr (std::is_same_v<M, float>) {
    w.f32(e.*f.member);
  } else if constexpr (std::is_integral_v<M>) {
    w.integer(e.*f.member);
  } else {
    for (float v : e.*f.member) w.f32(v);
  }
}
template <typename T, typename M>
void get(ByteReader& r, T& e, const fields::Plain<T, M>& f) {
  if constexpr (std::is_same_v<M, float>) {
    e.*f.member = r.f32(f.name);
  } else if constexpr (std::is_integral_v<M>) {
    e.*f.member = r.integer<M>(f.name);
  } else {
    for (float& v : e.*f.member) v = r.f32(f.name);
  }
}

template <typename T>
void put(ByteWriter& w, const T& e, const fields::EyeOf<T>& f) {
  w.integer(static_cast<std::uint32_t>(e.*f.member));
}
template <typename T>
void get(ByteReader& r, T& e, const fields::EyeOf<T>& f) {
  const auto eye = r.integer<std::uint32_t>(f.name);
  if (eye >= fields::kEyeNames.size()) {
    throw ProtocolError(ErrorCode::InvalidArgument, std::string(fields::Description<T>::kName) + " eye " +
                                                        std::to_string(eye) + " is not 0.." +
                                                        std::to_string(fields::kEyeNames.size() - 1));
  }
  e.*f.member = static_cast<Eye>(eye);
}

template <typename T>
void put(ByteWriter& w, const T& e, const fields::Viewport<T>& f) {
  for (auto member : {f.x, f.y, f.width, f.height}) w.integer(e.*member);
}
template <typename T>
void get(ByteReader& r, T& e, const fields::Viewport<T>& f) {
  for (auto member : {f.x, f.y, f.width, f.height}) e.*member = r.integer<std::uint32_t>(f.name);
}

// Declared ahead: put_fields and get_fields reach them for a Counted field.
template <typename T, typename Item, std::size_t N>
void put(ByteWriter& w, const T& e, const fields::Counted<T, Item, N>& f);
template <typename T, typename Item, std::size_t N>
void get(ByteReader& r, T& e, const fields::Counted<T, Item, N>& f);

template <typename T>
void put_fields(ByteWriter& w, const T& e) {
  fields::for_each_field<T>([&](const auto& f) { put(w, e, f); });
}
template <typename T>
void get_fields(ByteReader& r, T& e) {
  fields::for_each_field<T>([&](const auto& f) { get(r, e, f); });
}

template <typename T, typename Item, std::size_t N>
void put(ByteWriter& w, const T& e, const fields::Counted<T, Item, N>& f) {
  w.integer(e.*f.count);
  for (const Item& item : e.*f.items) put_fields(w, item);
}
template <typename T, typename Item, std::size_t N>
void get(ByteReader& r, T& e, const fields::Counted<T, Item, N>& f) {
  e.*f.count = r.integer<std::uint32_t>(f.name);
  if (e.*f.count > N) {
    throw ProtocolError(ErrorCode::InvalidArgument, std::string(fields::Description<T>::kName) + " element has " +
                                                        std::to_string(e.*f.count) + " " + std::string(f.name) +
                                                        ", at most " + std::to_string(N));
  }
  for (Item& item : e.*f.items) get_fields(r, item);
}

template <typename T>
Bytes encode_described(const T& e) {
  Bytes out;
  ByteWriter w(out);
  put_fields(w, e);
  out.resize(fields::Description<T>::kSize, std::byte{0});  // the layout's reserved tail
  return out;
}

template <typename T>
T decode_described(std::span<const std::byte> bytes) {
  require_size(bytes, fields::Description<T>::kSize, fields::Description<T>::kName);
  ByteReader r(bytes);
  T e;
  get_fields(r, e);
  return e;
}

}  // namespace

std::optional<std::uint32_t> fixed_element_size(PoolKind kind) {
  switch (kind) {
    case PoolKind::Projector: return kProjectorElementSize;
    case PoolKind::Pipe: return kPipeElementSize;
    case PoolKind::Sensor: return kSensorElementSize;
    case PoolKind::Data: return std::nullopt;
  }
  return std::nullopt;
}

std::string_view kind_name(PoolKind kind) {
  switch (kind) {
    case PoolKind::Projector: return "projector";
    case PoolKind::Pipe: return "pipe";
    case PoolKind::Sensor: return "sensor";
    case PoolKind::Data: return "data";
  }
  return "unknown";
}

std::optional<PoolKind> kind_from_name(std::string_view name) {
  for (auto kind : {PoolKind::Projector, PoolKind::Pipe, PoolKind::Sensor, PoolKind::Data}) {
    if (kind_name(kind) == name) return kind;
  }
  return std::nullopt;
}

Bytes encode(const ProjectorElement& e) { return encode_described(e); }
Bytes encode(const PipeElement& e) { return encode_described(e); }
Bytes encode(const SensorElement& e) { return encode_described(e); }
ProjectorElement decode_projector(std::span<const std::byte> bytes) { return decode_described<ProjectorElement>(bytes); }
PipeElement decode_pipe(std::span<const std::byte> bytes) { return decode_described<PipeElement>(bytes); }
SensorElement decode_sensor(std::span<const std::byte> bytes) { return decode_described<SensorElement>(bytes); }

Bytes encode_floats(std::span<const float> values) {
  Bytes out;
  out.reserve(values.size() * 4);
  ByteWriter w(out);
  for (float v : values) w.f32(v);
  return out;
}

std::vector<float> decode_floats(std::span<const std::byte> bytes) {
  if (bytes.size() % 4 != 0) {
    throw ProtocolError(ErrorCode::WrongElementSize,
                        "data element of " + std::to_string(bytes.size()) + " bytes is not a whole number of floats");
  }
  ByteReader r(bytes);
  std::vector<float> values(bytes.size() / 4);
  for (float& v : values) v = r.f32("float");
  return values;
}

}  // namespace aquapool::pools
