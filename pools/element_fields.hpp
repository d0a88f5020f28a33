#pragma once
// The one description of each element type: its fields in wire order, each with the
// name it has in JSON and in error messages. elements.cpp derives the binary layout
// from it and element_json.cpp the JSON form, so a field added here appears in both,
// in the same place, under the same name. Internal to pools/.

#include <array>
#include <cstdint>
#include <string_view>
#include <tuple>

#include "pools/elements.hpp"

namespace aquapool::pools::fields {

// A number, or a fixed array of floats: the same value in both forms.
template <typename T, typename M>
struct Plain {
  std::string_view name;
  M T::*member;
};
// Spelled out because clang before 17 deduces no template arguments for aggregates.
template <typename T, typename M>
Plain(std::string_view, M T::*) -> Plain<T, M>;

// An eye: u32 0..2 on the wire, "mono", "left" or "right" in JSON.
template <typename T>
struct EyeOf {
  std::string_view name;
  Eye T::*member;
};
inline constexpr std::array<std::string_view, 3> kEyeNames = {"mono", "left", "right"};

// Four u32 on the wire, one [x, y, width, height] array in JSON.
template <typename T>
struct Viewport {
  std::string_view name;
  std::uint32_t T::*x;
  std::uint32_t T::*y;
  std::uint32_t T::*width;
  std::uint32_t T::*height;
};

// A u32 count, then all N slots on the wire (unused ones zero); in JSON an array of
// `count` objects, the count implied.
template <typename T, typename Item, std::size_t N>
struct Counted {
  std::string_view name;
  std::uint32_t T::*count;
  std::array<Item, N> T::*items;
};

// Each description: the type's name in errors ("pipe element has ...") and its fields.
template <typename T>
struct Description;

template <>
struct Description<ProjectorElement> {
  static constexpr std::string_view kName = "projector";
  static constexpr std::uint32_t kSize = kProjectorElementSize;
  static constexpr auto kFields = std::tuple{
      Plain{"eye", &ProjectorElement::eye},
      Plain{"lower_left", &ProjectorElement::lower_left},
      Plain{"lower_right", &ProjectorElement::lower_right},
      Plain{"upper_left", &ProjectorElement::upper_left},
      Plain{"near", &ProjectorElement::near_plane},
      Plain{"far", &ProjectorElement::far_plane},
      Plain{"eye_separation", &ProjectorElement::eye_separation},
      Plain{"sensor", &ProjectorElement::sensor},
      Plain{"head_to_eye", &ProjectorElement::head_to_eye},
  };
};

template <>
struct Description<Channel> {
  static constexpr std::string_view kName = "channel";
  static constexpr auto kFields = std::tuple{
      Viewport<Channel>{"viewport", &Channel::x, &Channel::y, &Channel::width, &Channel::height},
      EyeOf<Channel>{"eye", &Channel::eye},
      Plain{"projector", &Channel::projector},
  };
};

template <>
struct Description<PipeElement> {
  static constexpr std::string_view kName = "pipe";
  static constexpr std::uint32_t kSize = kPipeElementSize;
  static constexpr auto kFields = std::tuple{
      Plain{"width", &PipeElement::width},
      Plain{"height", &PipeElement::height},
      Counted<PipeElement, Channel, kMaxChannels>{"channels", &PipeElement::channel_count, &PipeElement::channels},
  };
};

template <>
struct Description<SensorElement> {
  static constexpr std::string_view kName = "sensor";
  static constexpr std::uint32_t kSize = kSensorElementSize;
  static constexpr auto kFields = std::tuple{
      Plain{"id", &SensorElement::id},
      Plain{"buttons", &SensorElement::buttons},
      Plain{"timestamp_ns", &SensorElement::timestamp_ns},
      Plain{"position", &SensorElement::position},
      Plain{"orientation", &SensorElement::orientation},
      Plain{"valuators", &SensorElement::valuators},
  };
};

// Calls f(field) for each field of T, in wire order.
template <typename T, typename F>
void for_each_field(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, Description<T>::kFields);
}

}  // namespace aquapool::pools::fields
