#pragma once
// The one payload every compared system carries (docs/COMPARE.md): N floats whose
// first 24 bytes are a header — the writer's CLOCK_MONOTONIC send time, a sequence
// number that counts every message of a run, and the run's phase — and whose other
// floats all equal the sequence number, so each message changes the whole state.
// Publisher and subscribers share this host's clock, so receive − send needs no model.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace aquapool::bench::compare {

enum class ComparePhase : std::uint32_t {
  WarmUp = 1,    // sent until every receiver has heard one; never measured
  Measured = 2,  // the run itself
  End = 3,       // tells receivers to write their results and exit
};

struct PayloadHeader {
  std::int64_t sent_ns = 0;
  std::uint64_t sequence = 0;
  ComparePhase phase = ComparePhase::WarmUp;
};

inline constexpr std::size_t kPayloadHeaderBytes = 24;
inline constexpr std::uint32_t kMinPayloadFloats = kPayloadHeaderBytes / sizeof(float);

// Writes the header and the fill; throws std::invalid_argument when `payload` is
// shorter than the header or not a whole number of floats.
void fill_payload(std::span<std::byte> payload, const PayloadHeader& header);

// The header of a received payload; nullopt when it is too short, its phase is none
// of the three, or it carries no send time (a pool's all-zero initial state).
std::optional<PayloadHeader> read_payload_header(std::span<const std::byte> payload);

}  // namespace aquapool::bench::compare
