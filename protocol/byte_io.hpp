#pragma once
// Explicit little-endian encoding of integers, strings and byte runs. The reader
// never reads past its span and remembers the first field that did not fit, so a
// decoder can say exactly what was wrong.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace aquapool::protocol {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::byte>& out) : out_(out) {}

  template <typename T>
    requires std::is_integral_v<T>
  void integer(T value) {
    using U = std::make_unsigned_t<T>;
    auto bits = static_cast<U>(value);
    // Built on the stack and appended once: one capacity check per field, not per byte.
    std::array<std::byte, sizeof(T)> bytes;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      bytes[i] = static_cast<std::byte>(bits & 0xffu);
      if constexpr (sizeof(T) > 1) bits = static_cast<U>(bits >> 8);
    }
    raw(bytes);
  }

  void f32(float value) { integer(std::bit_cast<std::uint32_t>(value)); }
  void f64(double value) { integer(std::bit_cast<std::uint64_t>(value)); }

  // u16 length, then the characters.
  void string(std::string_view text) {
    integer(static_cast<std::uint16_t>(text.size()));
    raw(std::as_bytes(std::span(text.data(), text.size())));
  }

  template <std::size_t N>
  void fixed(const std::array<std::uint8_t, N>& bytes) {
    raw(std::as_bytes(std::span(bytes)));
  }

  // u32 length, then the bytes.
  void blob(std::span<const std::byte> bytes) {
    integer(static_cast<std::uint32_t>(bytes.size()));
    raw(bytes);
  }

  void raw(std::span<const std::byte> bytes) { out_.insert(out_.end(), bytes.begin(), bytes.end()); }

 private:
  std::vector<std::byte>& out_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::byte> in) : in_(in) {}

  bool ok() const { return failure_.empty(); }
  const std::string& failure() const { return failure_; }
  std::size_t remaining() const { return in_.size() - pos_; }

  template <typename T>
    requires std::is_integral_v<T>
  T integer(std::string_view field) {
    if (!need(sizeof(T), field)) return T{};
    using U = std::make_unsigned_t<T>;
    U bits = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      bits = static_cast<U>(bits | (static_cast<U>(std::to_integer<std::uint8_t>(in_[pos_ + i])) << (8 * i)));
    }
    pos_ += sizeof(T);
    return static_cast<T>(bits);
  }

  float f32(std::string_view field) { return std::bit_cast<float>(integer<std::uint32_t>(field)); }
  double f64(std::string_view field) { return std::bit_cast<double>(integer<std::uint64_t>(field)); }

  std::string string(std::string_view field, std::size_t max_length) {
    const auto length = integer<std::uint16_t>(field);
    if (!ok()) return {};
    if (length > max_length) {
      fail(std::string(field) + " is " + std::to_string(length) + " bytes, longer than the limit of " +
           std::to_string(max_length));
      return {};
    }
    if (!need(length, field)) return {};
    std::string text(reinterpret_cast<const char*>(in_.data() + pos_), length);
    pos_ += length;
    return text;
  }

  template <std::size_t N>
  std::array<std::uint8_t, N> fixed(std::string_view field) {
    std::array<std::uint8_t, N> bytes{};
    if (!need(N, field)) return bytes;
    std::memcpy(bytes.data(), in_.data() + pos_, N);
    pos_ += N;
    return bytes;
  }

  std::vector<std::byte> blob(std::string_view field) {
    const auto length = integer<std::uint32_t>(field);
    if (!ok() || !need(length, field)) return {};
    std::vector<std::byte> bytes(in_.begin() + static_cast<std::ptrdiff_t>(pos_),
                                 in_.begin() + static_cast<std::ptrdiff_t>(pos_ + length));
    pos_ += length;
    return bytes;
  }

  // A count of items that each take at least min_item_size bytes: checked against
  // what is left before anyone allocates room for them.
  std::uint32_t count(std::string_view field, std::size_t min_item_size) {
    const auto n = integer<std::uint32_t>(field);
    if (ok() && static_cast<std::uint64_t>(n) * min_item_size > remaining()) {
      fail(std::string(field) + " claims " + std::to_string(n) + " items but only " +
           std::to_string(remaining()) + " bytes are left");
      return 0;
    }
    return n;
  }

  void fail(std::string message) {
    if (failure_.empty()) failure_ = std::move(message);
  }

 private:
  bool need(std::size_t n, std::string_view field) {
    if (!ok()) return false;
    if (remaining() < n) {
      fail(std::string(field) + " needs " + std::to_string(n) + " bytes, " + std::to_string(remaining()) +
           " left");
      return false;
    }
    return true;
  }

  std::span<const std::byte> in_;
  std::size_t pos_ = 0;
  std::string failure_;
};

}  // namespace aquapool::protocol
