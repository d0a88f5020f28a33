#include "pools/element_json.hpp"

#include <cmath>
#include <limits>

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
void read(const json& j, const char* field, std::array<float, N>& out) {
  if (!j.contains(field)) return;
  const json& v = j.at(field);
  if (!v.is_array() || v.size() != N) bad_field(field, "must be an array of " + std::to_string(N) + " numbers");
  for (std::size_t i = 0; i < N; ++i) out[i] = to_float(v[i], field);
}

void read(const json& j, const char* field, float& out) {
  if (j.contains(field)) out = to_float(j.at(field), field);
}

template <typename Int>
void read_int(const json& j, const char* field, Int& out) {
  if (!j.contains(field)) return;
  const json& v = j.at(field);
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

}  // namespace

json element_to_json(PoolKind kind, std::span<const std::byte> bytes) {
  switch (kind) {
    case PoolKind::Projector: {
      const auto e = decode_projector(bytes);
      return {{"eye", e.eye},         {"lower_left", e.lower_left},   {"lower_right", e.lower_right},
              {"upper_left", e.upper_left}, {"near", e.near_plane}, {"far", e.far_plane},
              {"eye_separation", e.eye_separation}, {"sensor", e.sensor}, {"head_to_eye", e.head_to_eye}};
    }
    case PoolKind::Pipe: {
      const auto e = decode_pipe(bytes);
      json channels = json::array();
      for (std::uint32_t i = 0; i < e.channel_count; ++i) {
        const auto& c = e.channels[i];
        static constexpr const char* eyes[] = {"mono", "left", "right"};
        channels.push_back({{"viewport", {c.x, c.y, c.width, c.height}},
                            {"eye", eyes[static_cast<int>(c.eye)]},
                            {"projector", c.projector}});
      }
      return {{"width", e.width}, {"height", e.height}, {"channels", channels}};
    }
    case PoolKind::Sensor: {
      const auto e = decode_sensor(bytes);
      return {{"id", e.id},           {"buttons", e.buttons},         {"timestamp_ns", e.timestamp_ns},
              {"position", e.position}, {"orientation", e.orientation}, {"valuators", e.valuators}};
    }
    case PoolKind::Data: return decode_floats(bytes);
  }
  return nullptr;
}

Bytes element_from_json(PoolKind kind, const json& j, std::span<const std::byte> base) {
  switch (kind) {
    case PoolKind::Projector: {
      require_object(j, "projector");
      auto e = decode_projector(base);
      read(j, "eye", e.eye);
      read(j, "lower_left", e.lower_left);
      read(j, "lower_right", e.lower_right);
      read(j, "upper_left", e.upper_left);
      read(j, "near", e.near_plane);
      read(j, "far", e.far_plane);
      read(j, "eye_separation", e.eye_separation);
      read_int(j, "sensor", e.sensor);
      read(j, "head_to_eye", e.head_to_eye);
      return encode(e);
    }
    case PoolKind::Pipe: {
      require_object(j, "pipe");
      auto e = decode_pipe(base);
      read_int(j, "width", e.width);
      read_int(j, "height", e.height);
      if (j.contains("channels")) {
        const json& channels = j.at("channels");
        if (!channels.is_array() || channels.size() > kMaxChannels) {
          bad_field("channels", "must be an array of at most " + std::to_string(kMaxChannels) + " channels");
        }
        e.channel_count = static_cast<std::uint32_t>(channels.size());
        for (std::size_t i = 0; i < channels.size(); ++i) {
          const json& c = channels[i];
          const std::string at = "channels[" + std::to_string(i) + "]";
          if (!c.is_object()) bad_field(at, "must be an object");
          auto& out = e.channels[i];
          if (c.contains("viewport")) {
            const json& v = c.at("viewport");
            if (!v.is_array() || v.size() != 4) bad_field(at + ".viewport", "must be [x, y, width, height]");
            for (const auto& n : v) {
              if (!n.is_number_unsigned()) bad_field(at + ".viewport", "must hold non-negative integers");
            }
            out.x = v[0].get<std::uint32_t>();
            out.y = v[1].get<std::uint32_t>();
            out.width = v[2].get<std::uint32_t>();
            out.height = v[3].get<std::uint32_t>();
          }
          if (c.contains("eye")) {
            const json& eye = c.at("eye");
            if (eye == "mono") out.eye = Eye::Mono;
            else if (eye == "left") out.eye = Eye::Left;
            else if (eye == "right") out.eye = Eye::Right;
            else bad_field(at + ".eye", "must be \"mono\", \"left\" or \"right\", got " + eye.dump());
          }
          read_int(c, "projector", out.projector);
        }
      }
      return encode(e);
    }
    case PoolKind::Sensor: {
      require_object(j, "sensor");
      auto e = decode_sensor(base);
      read_int(j, "id", e.id);
      read_int(j, "buttons", e.buttons);
      read_int(j, "timestamp_ns", e.timestamp_ns);
      read(j, "position", e.position);
      read(j, "orientation", e.orientation);
      read(j, "valuators", e.valuators);
      return encode(e);
    }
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
