#include "pools/elements.hpp"

#include "protocol/byte_io.hpp"

namespace aquapool::pools {
namespace {

using protocol::ByteReader;
using protocol::ByteWriter;
using protocol::ErrorCode;
using protocol::ProtocolError;

template <std::size_t N>
void put(ByteWriter& w, const std::array<float, N>& values) {
  for (float v : values) w.f32(v);
}

template <std::size_t N>
void get(ByteReader& r, std::array<float, N>& values, std::string_view field) {
  for (float& v : values) v = r.f32(field);
}

void require_size(std::span<const std::byte> bytes, std::uint32_t expected, std::string_view kind) {
  if (bytes.size() != expected) {
    throw ProtocolError(ErrorCode::WrongElementSize, std::string(kind) + " element is " +
                                                         std::to_string(bytes.size()) + " bytes, expected " +
                                                         std::to_string(expected));
  }
}

void pad_to(Bytes& out, std::uint32_t size) { out.resize(size, std::byte{0}); }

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

Bytes encode(const ProjectorElement& e) {
  Bytes out;
  ByteWriter w(out);
  put(w, e.eye);
  put(w, e.lower_left);
  put(w, e.lower_right);
  put(w, e.upper_left);
  w.f32(e.near_plane);
  w.f32(e.far_plane);
  w.f32(e.eye_separation);
  w.integer(e.sensor);
  put(w, e.head_to_eye);
  pad_to(out, kProjectorElementSize);
  return out;
}

ProjectorElement decode_projector(std::span<const std::byte> bytes) {
  require_size(bytes, kProjectorElementSize, "projector");
  ByteReader r(bytes);
  ProjectorElement e;
  get(r, e.eye, "eye");
  get(r, e.lower_left, "lower_left");
  get(r, e.lower_right, "lower_right");
  get(r, e.upper_left, "upper_left");
  e.near_plane = r.f32("near");
  e.far_plane = r.f32("far");
  e.eye_separation = r.f32("eye_separation");
  e.sensor = r.integer<std::int32_t>("sensor");
  get(r, e.head_to_eye, "head_to_eye");
  return e;
}

Bytes encode(const PipeElement& e) {
  Bytes out;
  ByteWriter w(out);
  w.integer(e.width);
  w.integer(e.height);
  w.integer(e.channel_count);
  for (const auto& c : e.channels) {
    w.integer(c.x);
    w.integer(c.y);
    w.integer(c.width);
    w.integer(c.height);
    w.integer(static_cast<std::uint32_t>(c.eye));
    w.integer(c.projector);
  }
  pad_to(out, kPipeElementSize);
  return out;
}

PipeElement decode_pipe(std::span<const std::byte> bytes) {
  require_size(bytes, kPipeElementSize, "pipe");
  ByteReader r(bytes);
  PipeElement e;
  e.width = r.integer<std::uint32_t>("width");
  e.height = r.integer<std::uint32_t>("height");
  e.channel_count = r.integer<std::uint32_t>("channel_count");
  if (e.channel_count > kMaxChannels) {
    throw ProtocolError(ErrorCode::InvalidArgument, "pipe element has " + std::to_string(e.channel_count) +
                                                        " channels, at most " + std::to_string(kMaxChannels));
  }
  for (auto& c : e.channels) {
    c.x = r.integer<std::uint32_t>("x");
    c.y = r.integer<std::uint32_t>("y");
    c.width = r.integer<std::uint32_t>("width");
    c.height = r.integer<std::uint32_t>("height");
    const auto eye = r.integer<std::uint32_t>("eye");
    if (eye > 2) throw ProtocolError(ErrorCode::InvalidArgument, "channel eye " + std::to_string(eye) + " is not 0..2");
    c.eye = static_cast<Eye>(eye);
    c.projector = r.integer<std::uint32_t>("projector");
  }
  return e;
}

Bytes encode(const SensorElement& e) {
  Bytes out;
  ByteWriter w(out);
  w.integer(e.id);
  w.integer(e.buttons);
  w.integer(e.timestamp_ns);
  put(w, e.position);
  put(w, e.orientation);
  put(w, e.valuators);
  pad_to(out, kSensorElementSize);
  return out;
}

SensorElement decode_sensor(std::span<const std::byte> bytes) {
  require_size(bytes, kSensorElementSize, "sensor");
  ByteReader r(bytes);
  SensorElement e;
  e.id = r.integer<std::uint32_t>("id");
  e.buttons = r.integer<std::uint32_t>("buttons");
  e.timestamp_ns = r.integer<std::int64_t>("timestamp");
  get(r, e.position, "position");
  get(r, e.orientation, "orientation");
  get(r, e.valuators, "valuators");
  return e;
}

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
