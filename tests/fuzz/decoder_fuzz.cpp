// libFuzzer target for the frame decoder. Beyond "does not crash": whatever decodes
// must re-encode to exactly the bytes it came from (the wire format is canonical),
// and decode_exact must agree with decode.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "protocol/codec.hpp"

namespace {

using aquapool::protocol::Bytes;
using aquapool::protocol::DecodeLimits;
using aquapool::protocol::DecodeStatus;

void check(bool condition) {
  if (!condition) std::abort();
}

// Small enough that the fuzzer reaches the size check with short inputs.
constexpr DecodeLimits kLimits{.max_message_size = 64 * 1024};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace protocol = aquapool::protocol;
  const auto input = std::as_bytes(std::span(data, size));

  const protocol::DecodeResult stream = protocol::decode(input, kLimits);
  const protocol::DecodeResult exact = protocol::decode_exact(input, kLimits);
  check(exact.status != DecodeStatus::NeedMore);
  if (stream.status == DecodeStatus::Bad) check(exact.status == DecodeStatus::Bad && exact.error.code == stream.error.code);
  if (stream.status != DecodeStatus::Good) return 0;

  check(stream.consumed >= protocol::kHeaderSize && stream.consumed <= size);
  check((exact.status == DecodeStatus::Good) == (stream.consumed == size));

  const Bytes again = protocol::encode(stream.envelope);
  const auto original = input.first(stream.consumed);
  check(std::equal(again.begin(), again.end(), original.begin(), original.end()));

  const protocol::DecodeResult redecoded = protocol::decode_exact(again, kLimits);
  check(redecoded.status == DecodeStatus::Good);
  check(redecoded.envelope == stream.envelope);
  check(protocol::encode(redecoded.envelope) == again);
  return 0;
}
