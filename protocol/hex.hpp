#pragma once
// Bytes as lowercase hex and back: how nonces and proofs travel in JSON (the agent's
// control protocol, the console's login); the binary protocol carries them raw.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace aquapool::protocol {

std::string to_hex(std::span<const std::uint8_t> bytes);

// The value of one hex digit (either case), or -1.
int hex_digit(char c);

// nullopt unless `hex` is exactly 2·N hex digits.
template <std::size_t N>
std::optional<std::array<std::uint8_t, N>> from_hex(std::string_view hex) {
  if (hex.size() != 2 * N) return std::nullopt;
  std::array<std::uint8_t, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    const int high = hex_digit(hex[2 * i]), low = hex_digit(hex[2 * i + 1]);
    if (high < 0 || low < 0) return std::nullopt;
    out[i] = static_cast<std::uint8_t>(high * 16 + low);
  }
  return out;
}

}  // namespace aquapool::protocol
