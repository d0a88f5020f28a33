#pragma once
// The element schemas of the four pool kinds, and their fixed little-endian layout.
// The server stores elements as opaque bytes of the pool's element size; these types
// are how writers and render nodes read and write them.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "protocol/messages.hpp"

namespace aquapool::pools {

using protocol::Bytes;
using protocol::PoolKind;
using Vec3 = std::array<float, 3>;

// One user looking at one display through its window-on-world: the screen's
// lower-left, lower-right and upper-left corners in world units.
struct ProjectorElement {
  Vec3 eye{0, 0, 0};
  Vec3 lower_left{-1, -1, -1};
  Vec3 lower_right{1, -1, -1};
  Vec3 upper_left{-1, 1, -1};
  float near_plane = 0.1f;
  float far_plane = 100.0f;
  float eye_separation = 0.065f;
  std::int32_t sensor = -1;      // index of the sensor that drives the eye; -1: none
  Vec3 head_to_eye{0, 0, 0};    // offset from the sensor's pose to the eyes' midpoint
};

enum class Eye : std::uint8_t { Mono = 0, Left = 1, Right = 2 };

struct Channel {
  std::uint32_t x = 0, y = 0, width = 0, height = 0;  // viewport in the display's pixels
  Eye eye = Eye::Mono;
  std::uint32_t projector = 0;  // element of the projector pool this channel shows
};

inline constexpr std::size_t kMaxChannels = 4;

// One display: its resolution and the visual channels it shows.
struct PipeElement {
  std::uint32_t width = 0, height = 0;
  std::uint32_t channel_count = 0;
  std::array<Channel, kMaxChannels> channels{};
};

inline constexpr std::size_t kMaxValuators = 8;

// One tracked device: pose in world units, orientation as a unit quaternion (x, y, z, w).
struct SensorElement {
  std::uint32_t id = 0;
  std::uint32_t buttons = 0;
  std::int64_t timestamp_ns = 0;
  Vec3 position{0, 0, 0};
  std::array<float, 4> orientation{0, 0, 0, 1};
  std::array<float, kMaxValuators> valuators{};
};

inline constexpr std::uint32_t kProjectorElementSize = 80;
inline constexpr std::uint32_t kPipeElementSize = 108;
inline constexpr std::uint32_t kSensorElementSize = 76;
// A data element is a block of floats; 16 floats hold one 4×4 transform.
inline constexpr std::uint32_t kDefaultDataElementSize = 64;

// The fixed element size of a kind, or nullopt for data pools, whose size is chosen
// at allocation.
std::optional<std::uint32_t> fixed_element_size(PoolKind kind);
std::string_view kind_name(PoolKind kind);
std::optional<PoolKind> kind_from_name(std::string_view name);

Bytes encode(const ProjectorElement& e);
Bytes encode(const PipeElement& e);
Bytes encode(const SensorElement& e);
Bytes encode_floats(std::span<const float> values);

// Each throws protocol::ProtocolError(WrongElementSize) if the span has the wrong size.
ProjectorElement decode_projector(std::span<const std::byte> bytes);
PipeElement decode_pipe(std::span<const std::byte> bytes);
SensorElement decode_sensor(std::span<const std::byte> bytes);
std::vector<float> decode_floats(std::span<const std::byte> bytes);

}  // namespace aquapool::pools
