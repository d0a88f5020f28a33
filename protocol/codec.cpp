#include "protocol/codec.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "protocol/byte_io.hpp"

namespace aquapool::protocol {
namespace {

// --- payload encoders -------------------------------------------------------------

void put(ByteWriter& w, const Challenge& m) {
  w.fixed(m.server_nonce);
  w.string(m.server_name);
}
void put(ByteWriter& w, const Handshake& m) {
  w.string(m.client_name);
  w.string(m.role);
  w.fixed(m.client_nonce);
  w.fixed(m.proof);
}
void put(ByteWriter& w, const Welcome& m) {
  w.integer(m.session_id);
  w.fixed(m.server_proof);
  w.integer(m.idle_timeout_ms);
}
void put(ByteWriter& w, const Allocate& m) {
  w.string(m.name);
  w.integer(static_cast<std::uint8_t>(m.kind));
  w.integer(m.element_count);
  w.integer(m.element_size);
}
void put(ByteWriter& w, const Attach& m) { w.string(m.name); }
void put(ByteWriter& w, const PoolInfo& m) {
  w.integer(m.pool_id);
  w.string(m.name);
  w.integer(static_cast<std::uint8_t>(m.kind));
  w.integer(m.element_size);
  w.integer(m.element_count);
  w.integer(m.version);
}
void put(ByteWriter&, const ListPools&) {}
void put(ByteWriter& w, const PoolList& m) {
  w.integer(static_cast<std::uint32_t>(m.pools.size()));
  for (const auto& p : m.pools) put(w, p);
}
void put(ByteWriter& w, const Subscribe& m) { w.integer(m.pool_id); }
void put(ByteWriter& w, const Unsubscribe& m) { w.integer(m.pool_id); }
void put_ranges(ByteWriter& w, const std::vector<ElementRange>& ranges) {
  w.integer(static_cast<std::uint32_t>(ranges.size()));
  for (const auto& r : ranges) {
    w.integer(r.first);
    w.integer(r.count);
    w.blob(r.bytes);
  }
}
void put(ByteWriter& w, const WriteBatch& m) {
  w.integer(m.pool_id);
  w.integer(m.present_at_ns);
  put_ranges(w, m.ranges);
}
void put(ByteWriter& w, const WriteAck& m) {
  w.integer(m.pool_id);
  w.integer(m.version);
  w.integer(m.commit_time_ns);
}
void put(ByteWriter& w, const Update& m) {
  w.integer(m.pool_id);
  w.integer(m.version);
  w.integer(m.commit_time_ns);
  w.integer(m.present_at_ns);
  w.integer(m.commits);
  put_ranges(w, m.ranges);
}
void put(ByteWriter& w, const Snapshot& m) {
  put(w, m.pool);
  w.integer(m.commit_time_ns);
  w.integer(m.present_at_ns);
  w.blob(m.data);
}
void put(ByteWriter& w, const ClockPing& m) { w.integer(m.t1); }
void put(ByteWriter& w, const ClockPong& m) {
  w.integer(m.t1);
  w.integer(m.t2);
  w.integer(m.t3);
  w.fixed(m.clock_domain);
}
void put(ByteWriter& w, const BarrierArrive& m) {
  w.string(m.group);
  w.integer(m.frame);
  w.integer(m.version);
  w.integer(m.expected);
}
void put(ByteWriter& w, const BarrierRelease& m) {
  w.string(m.group);
  w.integer(m.frame);
  w.integer(m.version);
  w.integer(m.present_at_ns);
  w.integer(m.members);
}
void put(ByteWriter& w, const ErrorMessage& m) {
  w.integer(static_cast<std::uint16_t>(m.code));
  w.string(m.message);
}
void put(ByteWriter&, const Ack&) {}
void put(ByteWriter&, const Bye&) {}
void put(ByteWriter&, const StatsRequest&) {}
void put(ByteWriter& w, const Stats& m) {
  w.integer(static_cast<std::uint32_t>(m.entries.size()));
  for (const auto& e : m.entries) {
    w.string(e.name);
    w.f64(e.value);
  }
}
void put(ByteWriter& w, const Resume& m) {
  w.integer(m.pool_id);
  w.integer(m.history_id);
  w.integer(m.held_version);
}
void put(ByteWriter& w, const Resumed& m) {
  w.integer(static_cast<std::uint8_t>(m.mode));
  w.integer(m.history_id);
  w.integer(m.held_version);
  put(w, m.update);
}

// Room enough for a frame of `message`: its bulk bytes exactly, a generous margin for
// the fields. Reserved before encoding, a big payload is copied once into a buffer of
// the right size instead of into one that reallocates and copies as it grows.
std::size_t size_hint(const Message& message) {
  constexpr std::size_t kFields = 128;
  const auto ranges = [](const std::vector<ElementRange>& rs) {
    std::size_t n = 0;
    for (const auto& r : rs) n += 12 + r.bytes.size();
    return n;
  };
  if (const auto* m = std::get_if<Update>(&message)) return kFields + ranges(m->ranges);
  if (const auto* m = std::get_if<WriteBatch>(&message)) return kFields + ranges(m->ranges);
  if (const auto* m = std::get_if<Resumed>(&message)) return kFields + ranges(m->update.ranges);
  if (const auto* m = std::get_if<Snapshot>(&message)) return kFields + m->pool.name.size() + m->data.size();
  return kFields;
}

// --- payload decoders -------------------------------------------------------------

constexpr std::size_t kMaxErrorText = 4096;

PoolKind read_kind(ByteReader& r) {
  const auto raw = r.integer<std::uint8_t>("pool kind");
  if (r.ok() && (raw < 1 || raw > 4)) r.fail("pool kind " + std::to_string(raw) + " is not one of 1..4");
  return static_cast<PoolKind>(raw);
}

void get(ByteReader& r, Challenge& m) {
  m.server_nonce = r.fixed<kNonceSize>("server nonce");
  m.server_name = r.string("server name", kMaxNameLength);
}
void get(ByteReader& r, Handshake& m) {
  m.client_name = r.string("client name", kMaxNameLength);
  m.role = r.string("role", kMaxNameLength);
  m.client_nonce = r.fixed<kNonceSize>("client nonce");
  m.proof = r.fixed<kProofSize>("proof");
}
void get(ByteReader& r, Welcome& m) {
  m.session_id = r.integer<std::uint64_t>("session id");
  m.server_proof = r.fixed<kProofSize>("server proof");
  m.idle_timeout_ms = r.integer<std::uint32_t>("idle timeout");
}
void get(ByteReader& r, Allocate& m) {
  m.name = r.string("pool name", kMaxNameLength);
  m.kind = read_kind(r);
  m.element_count = r.integer<std::uint32_t>("element count");
  m.element_size = r.integer<std::uint32_t>("element size");
}
void get(ByteReader& r, Attach& m) { m.name = r.string("pool name", kMaxNameLength); }
void get(ByteReader& r, PoolInfo& m) {
  m.pool_id = r.integer<std::uint32_t>("pool id");
  m.name = r.string("pool name", kMaxNameLength);
  m.kind = read_kind(r);
  m.element_size = r.integer<std::uint32_t>("element size");
  m.element_count = r.integer<std::uint32_t>("element count");
  m.version = r.integer<std::uint64_t>("pool version");
}
void get(ByteReader&, ListPools&) {}
void get(ByteReader& r, PoolList& m) {
  const auto n = r.count("pool count", 23);
  m.pools.resize(n);
  for (auto& p : m.pools) get(r, p);
}
void get(ByteReader& r, Subscribe& m) { m.pool_id = r.integer<std::uint32_t>("pool id"); }
void get(ByteReader& r, Unsubscribe& m) { m.pool_id = r.integer<std::uint32_t>("pool id"); }
void get_ranges(ByteReader& r, std::vector<ElementRange>& ranges) {
  const auto n = r.count("range count", 12);
  ranges.resize(n);
  for (auto& range : ranges) {
    range.first = r.integer<std::uint32_t>("range first index");
    range.count = r.integer<std::uint32_t>("range element count");
    range.bytes = r.blob("range bytes");
  }
}
void get(ByteReader& r, WriteBatch& m) {
  m.pool_id = r.integer<std::uint32_t>("pool id");
  m.present_at_ns = r.integer<std::int64_t>("present-at time");
  get_ranges(r, m.ranges);
}
void get(ByteReader& r, WriteAck& m) {
  m.pool_id = r.integer<std::uint32_t>("pool id");
  m.version = r.integer<std::uint64_t>("pool version");
  m.commit_time_ns = r.integer<std::int64_t>("commit time");
}
void get(ByteReader& r, Update& m) {
  m.pool_id = r.integer<std::uint32_t>("pool id");
  m.version = r.integer<std::uint64_t>("pool version");
  m.commit_time_ns = r.integer<std::int64_t>("commit time");
  m.present_at_ns = r.integer<std::int64_t>("present-at time");
  m.commits = r.integer<std::uint32_t>("commit count");
  get_ranges(r, m.ranges);
}
void get(ByteReader& r, Snapshot& m) {
  get(r, m.pool);
  m.commit_time_ns = r.integer<std::int64_t>("commit time");
  m.present_at_ns = r.integer<std::int64_t>("present-at time");
  m.data = r.blob("snapshot data");
}
void get(ByteReader& r, ClockPing& m) { m.t1 = r.integer<std::int64_t>("t1"); }
void get(ByteReader& r, ClockPong& m) {
  m.t1 = r.integer<std::int64_t>("t1");
  m.t2 = r.integer<std::int64_t>("t2");
  m.t3 = r.integer<std::int64_t>("t3");
  m.clock_domain = r.fixed<std::tuple_size_v<ClockDomain>>("clock domain");
}
void get(ByteReader& r, BarrierArrive& m) {
  m.group = r.string("barrier group", kMaxNameLength);
  m.frame = r.integer<std::uint64_t>("frame");
  m.version = r.integer<std::uint64_t>("version drawn");
  m.expected = r.integer<std::uint32_t>("expected members");
}
void get(ByteReader& r, BarrierRelease& m) {
  m.group = r.string("barrier group", kMaxNameLength);
  m.frame = r.integer<std::uint64_t>("frame");
  m.version = r.integer<std::uint64_t>("release version");
  m.present_at_ns = r.integer<std::int64_t>("present-at time");
  m.members = r.integer<std::uint32_t>("members arrived");
}
void get(ByteReader& r, ErrorMessage& m) {
  m.code = static_cast<ErrorCode>(r.integer<std::uint16_t>("error code"));
  m.message = r.string("error message", kMaxErrorText);
}
void get(ByteReader&, Ack&) {}
void get(ByteReader&, Bye&) {}
void get(ByteReader&, StatsRequest&) {}
void get(ByteReader& r, Stats& m) {
  const auto n = r.count("stats count", 10);  // u16 name length, f64 value
  m.entries.resize(n);
  for (auto& e : m.entries) {
    e.name = r.string("stats name", kMaxNameLength);
    e.value = r.f64("stats value");
    // A counter or gauge is a number; NaN would also make a decoded Stats unequal to itself.
    if (r.ok() && !std::isfinite(e.value)) r.fail("stats value of " + e.name + " is not finite");
  }
}
void get(ByteReader& r, Resume& m) {
  m.pool_id = r.integer<std::uint32_t>("pool id");
  m.history_id = r.integer<std::uint64_t>("history id");
  m.held_version = r.integer<std::uint64_t>("held version");
}
void get(ByteReader& r, Resumed& m) {
  const auto mode = r.integer<std::uint8_t>("resume mode");
  if (r.ok() && mode != 1 && mode != 2) r.fail("resume mode " + std::to_string(mode) + " is not 1 or 2");
  m.mode = static_cast<ResumeMode>(mode);
  m.history_id = r.integer<std::uint64_t>("history id");
  m.held_version = r.integer<std::uint64_t>("held version");
  get(r, m.update);
}

template <std::size_t I = 0>
bool make_message(std::uint16_t type, Message& out) {
  if constexpr (I < std::variant_size_v<Message>) {
    if (type == static_cast<std::uint16_t>(std::variant_alternative_t<I, Message>::kType)) {
      out.emplace<I>();
      return true;
    }
    return make_message<I + 1>(type, out);
  } else {
    return false;
  }
}

DecodeResult bad(ErrorCode code, std::string message) {
  DecodeResult result;
  result.status = DecodeStatus::Bad;
  result.error = {code, std::move(message)};
  return result;
}

FrameHeader read_header(std::span<const std::byte> input) {
  ByteReader r(input.first(kHeaderSize));
  FrameHeader h;
  h.magic = r.integer<std::uint32_t>("magic");
  h.version = r.integer<std::uint16_t>("version");
  h.type = r.integer<std::uint16_t>("type");
  h.request_id = r.integer<std::uint32_t>("request id");
  h.payload_length = r.integer<std::uint32_t>("payload length");
  return h;
}

// Rejects garbage as soon as the bytes present contradict the magic, without waiting
// for a whole header: a peer sending noise is told at once.
bool magic_prefix_matches(std::span<const std::byte> input) {
  const std::size_t n = input.size() < 4 ? input.size() : 4;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::to_integer<std::uint32_t>(input[i]) != ((kMagic >> (8 * i)) & 0xffu)) return false;
  }
  return true;
}

}  // namespace

MessageType type_of(const Message& message) {
  return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::kType; }, message);
}

std::string_view message_type_name(MessageType type) {
  std::string_view name = "Unknown";
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((std::variant_alternative_t<I, Message>::kType == type ? (name = std::variant_alternative_t<I, Message>::kName, 0) : 0),
     ...);
  }(std::make_index_sequence<std::variant_size_v<Message>>{});
  return name;
}

void encode_header(MessageType type, std::uint32_t request_id, std::uint32_t payload_length,
                   std::vector<std::byte>& out) {
  ByteWriter w(out);
  w.integer(kMagic);
  w.integer(kProtocolVersion);
  w.integer(static_cast<std::uint16_t>(type));
  w.integer(request_id);
  w.integer(payload_length);
}

void encode(const Envelope& envelope, std::vector<std::byte>& out) {
  const std::size_t start = out.size();
  encode_header(type_of(envelope.message), envelope.request_id, 0, out);  // payload length patched below
  ByteWriter w(out);
  std::visit([&](const auto& m) { put(w, m); }, envelope.message);

  const auto payload = static_cast<std::uint32_t>(out.size() - start - kHeaderSize);
  for (std::size_t i = 0; i < 4; ++i) {
    out[start + 12 + i] = static_cast<std::byte>((payload >> (8 * i)) & 0xffu);
  }
}

Bytes encode(const Envelope& envelope) {
  Bytes out;
  out.reserve(kHeaderSize + size_hint(envelope.message));
  encode(envelope, out);
  return out;
}

DecodeResult decode(std::span<const std::byte> input, const DecodeLimits& limits) {
  if (!magic_prefix_matches(input)) return bad(ErrorCode::BadMagic, "the stream does not start with the AQPL magic");
  if (input.size() < kHeaderSize) return {};

  const FrameHeader h = read_header(input);
  if (h.version != kProtocolVersion) {
    return bad(ErrorCode::UnsupportedVersion, "protocol version " + std::to_string(h.version) +
                                                  " is not supported (this side speaks " +
                                                  std::to_string(kProtocolVersion) + ")");
  }
  const std::uint64_t total = kHeaderSize + std::uint64_t{h.payload_length};
  if (total > limits.max_message_size) {
    return bad(ErrorCode::MessageTooLarge, "message of " + std::to_string(total) + " bytes exceeds the limit of " +
                                               std::to_string(limits.max_message_size));
  }
  Envelope envelope;
  envelope.request_id = h.request_id;
  if (!make_message(h.type, envelope.message)) {
    return bad(ErrorCode::UnknownType, "message type " + std::to_string(h.type) + " is unknown");
  }
  if (input.size() < total) return {};

  ByteReader r(input.subspan(kHeaderSize, h.payload_length));
  std::visit([&](auto& m) { get(r, m); }, envelope.message);
  // Named only on failure: a good message, the common case, costs no lookup or string.
  const auto type_name = [&] { return std::string(message_type_name(type_of(envelope.message))); };
  if (!r.ok()) return bad(ErrorCode::MalformedPayload, type_name() + ": " + r.failure());
  if (r.remaining() != 0) {
    return bad(ErrorCode::MalformedPayload,
               type_name() + ": " + std::to_string(r.remaining()) + " unexpected bytes after the payload");
  }
  DecodeResult result;
  result.status = DecodeStatus::Good;
  result.consumed = static_cast<std::size_t>(total);
  result.envelope = std::move(envelope);
  return result;
}

DecodeResult decode_exact(std::span<const std::byte> input, const DecodeLimits& limits) {
  DecodeResult result = decode(input, limits);
  if (result.status == DecodeStatus::NeedMore) {
    if (input.size() < kHeaderSize) {
      return bad(ErrorCode::TruncatedHeader, "header needs " + std::to_string(kHeaderSize) + " bytes, got " +
                                                 std::to_string(input.size()));
    }
    const FrameHeader h = read_header(input);
    return bad(ErrorCode::TruncatedPayload, "payload needs " + std::to_string(h.payload_length) + " bytes, got " +
                                                std::to_string(input.size() - kHeaderSize));
  }
  if (result.status == DecodeStatus::Good && result.consumed != input.size()) {
    return bad(ErrorCode::MalformedPayload,
               std::to_string(input.size() - result.consumed) + " bytes follow the message");
  }
  return result;
}

}  // namespace aquapool::protocol
