#include "bench/compare/payload.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace aquapool::bench::compare {

void fill_payload(std::span<std::byte> payload, const PayloadHeader& header) {
  if (payload.size() < kPayloadHeaderBytes || payload.size() % sizeof(float) != 0) {
    throw std::invalid_argument("compare payload of " + std::to_string(payload.size()) +
                                " bytes: needs a whole number of floats, at least " +
                                std::to_string(kMinPayloadFloats));
  }
  const auto phase = static_cast<std::uint32_t>(header.phase);
  const std::uint32_t padding = 0;
  std::memcpy(payload.data(), &header.sent_ns, 8);
  std::memcpy(payload.data() + 8, &header.sequence, 8);
  std::memcpy(payload.data() + 16, &phase, 4);
  std::memcpy(payload.data() + 20, &padding, 4);
  const auto fill = static_cast<float>(header.sequence);
  for (std::size_t offset = kPayloadHeaderBytes; offset < payload.size(); offset += sizeof(float)) {
    std::memcpy(payload.data() + offset, &fill, sizeof(float));
  }
}

std::optional<PayloadHeader> read_payload_header(std::span<const std::byte> payload) {
  if (payload.size() < kPayloadHeaderBytes) return std::nullopt;
  PayloadHeader header;
  std::uint32_t phase = 0;
  std::memcpy(&header.sent_ns, payload.data(), 8);
  std::memcpy(&header.sequence, payload.data() + 8, 8);
  std::memcpy(&phase, payload.data() + 16, 4);
  if (header.sent_ns <= 0) return std::nullopt;
  if (phase < static_cast<std::uint32_t>(ComparePhase::WarmUp) || phase > static_cast<std::uint32_t>(ComparePhase::End)) {
    return std::nullopt;
  }
  header.phase = static_cast<ComparePhase>(phase);
  return header;
}

}  // namespace aquapool::bench::compare
