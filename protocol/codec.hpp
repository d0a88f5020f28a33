#pragma once
// Encoding and decoding of framed messages on byte spans. No sockets: a session feeds
// whatever bytes it has and gets back good (one message), need-more or bad (an error
// naming what was wrong). The size limit is checked on the header, before any
// payload is buffered or allocated.

#include <cstddef>
#include <cstdint>
#include <span>

#include "protocol/messages.hpp"

namespace aquapool::protocol {

struct FrameHeader {
  std::uint32_t magic = 0;
  std::uint16_t version = 0;
  std::uint16_t type = 0;
  std::uint32_t request_id = 0;
  std::uint32_t payload_length = 0;
};

enum class DecodeStatus { Good, NeedMore, Bad };

struct DecodeResult {
  DecodeStatus status = DecodeStatus::NeedMore;
  std::size_t consumed = 0;  // bytes of the input that made up the message (Good only)
  Envelope envelope;         // valid when Good
  Error error;               // valid when Bad
};

struct DecodeLimits {
  std::uint32_t max_message_size = kDefaultMaxMessageSize;  // header + payload
};

// Appends one framed message to `out`.
void encode(const Envelope& envelope, std::vector<std::byte>& out);
Bytes encode(const Envelope& envelope);

// Appends a frame header alone: `type`, `request_id` and a payload length of
// `payload_length`, in this version's framing. encode() writes its headers with it; a
// tool that tests a peer's framing (aquapool-bench badclients) sends one that announces
// a payload it never sends.
void encode_header(MessageType type, std::uint32_t request_id, std::uint32_t payload_length,
                   std::vector<std::byte>& out);


// Decodes the first message of `input`, a stream that may continue beyond it.
DecodeResult decode(std::span<const std::byte> input, const DecodeLimits& limits = {});

// Decodes `input` as one complete message: a short input is an error (truncated
// header or payload) rather than need-more, and so are bytes after the message.
DecodeResult decode_exact(std::span<const std::byte> input, const DecodeLimits& limits = {});

}  // namespace aquapool::protocol
