#pragma once
// Hand-built frames, for the inputs the encoder never produces: wrong magic, other
// versions, unknown types, lying lengths and payloads.

#include <cstdint>
#include <functional>

#include "protocol/byte_io.hpp"
#include "protocol/messages.hpp"

namespace aquapool::protocol::testing {

struct RawHeader {
  std::uint32_t magic = kMagic;
  std::uint16_t version = kProtocolVersion;
  std::uint16_t type = 0;
  std::uint32_t request_id = 0;
  std::uint32_t payload_length = 0;
};

inline Bytes header_bytes(const RawHeader& h) {
  Bytes out;
  ByteWriter w(out);
  w.integer(h.magic);
  w.integer(h.version);
  w.integer(h.type);
  w.integer(h.request_id);
  w.integer(h.payload_length);
  return out;
}

// A frame of `type` whose payload is whatever `write` puts there, with the true length.
inline Bytes raw_frame(MessageType type, const std::function<void(ByteWriter&)>& write) {
  Bytes payload;
  ByteWriter w(payload);
  write(w);
  Bytes out = header_bytes({.type = static_cast<std::uint16_t>(type),
                            .payload_length = static_cast<std::uint32_t>(payload.size())});
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

}  // namespace aquapool::protocol::testing
