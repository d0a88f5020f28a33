#pragma once
// The wire messages of the aquapool protocol, as plain values. No I/O here: codec.hpp
// turns them into bytes and back. Each compares member by member, so a decoded
// message can be checked against the one that was encoded.
//
// Frame layout (all integers little-endian):
//   u32 magic "AQPL" | u16 protocol version | u16 message type | u32 request id | u32 payload length
// followed by the payload. Replies echo the request id of the request they answer;
// messages the server pushes on its own (Update, BarrierRelease) carry request id 0.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "protocol/error.hpp"

namespace aquapool::protocol {

inline constexpr std::uint32_t kMagic = 0x4c505141;  // bytes 'A' 'Q' 'P' 'L'
inline constexpr std::uint16_t kProtocolVersion = 1;
inline constexpr std::size_t kHeaderSize = 16;
inline constexpr std::uint32_t kDefaultMaxMessageSize = 1u << 20;
inline constexpr std::size_t kMaxNameLength = 128;
inline constexpr std::size_t kNonceSize = 32;
inline constexpr std::size_t kProofSize = 32;  // HMAC-SHA256

using Nonce = std::array<std::uint8_t, kNonceSize>;
using Proof = std::array<std::uint8_t, kProofSize>;
using Bytes = std::vector<std::byte>;

enum class PoolKind : std::uint8_t { Projector = 1, Pipe = 2, Sensor = 3, Data = 4 };

// Server → client, first thing on every connection: a fresh nonce the client must
// sign. A fresh nonce per connection is what makes a recorded handshake useless.
struct Challenge {
  Nonce server_nonce{};
  std::string server_name;

  bool operator==(const Challenge&) const = default;
};

// Client → server. proof = HMAC-SHA256(token, "aquapool-client" | server_nonce |
// client_nonce | client_name | role); the token itself never crosses the wire.
struct Handshake {
  std::string client_name;
  std::string role;
  Nonce client_nonce{};
  Proof proof{};

  bool operator==(const Handshake&) const = default;
};

// Server → client. server_proof = HMAC-SHA256(token, "aquapool-server" | client_nonce |
// server_nonce) lets the client know it reached a server holding the same secret.
struct Welcome {
  std::uint64_t session_id = 0;
  Proof server_proof{};

  bool operator==(const Welcome&) const = default;
};

// element_size 0 asks for the kind's fixed size; data pools may choose any size that
// is a positive multiple of 4 (a block of floats).
struct Allocate {
  std::string name;
  PoolKind kind = PoolKind::Data;
  std::uint32_t element_count = 0;
  std::uint32_t element_size = 0;

  bool operator==(const Allocate&) const = default;
};

struct Attach {
  std::string name;

  bool operator==(const Attach&) const = default;
};

struct PoolInfo {
  std::uint32_t pool_id = 0;
  std::string name;
  PoolKind kind = PoolKind::Data;
  std::uint32_t element_size = 0;
  std::uint32_t element_count = 0;
  std::uint64_t version = 0;

  bool operator==(const PoolInfo&) const = default;
};

struct ListPools {
  bool operator==(const ListPools&) const = default;
};

struct PoolList {
  std::vector<PoolInfo> pools;

  bool operator==(const PoolList&) const = default;
};

struct Subscribe {
  std::uint32_t pool_id = 0;

  bool operator==(const Subscribe&) const = default;
};

struct Unsubscribe {
  std::uint32_t pool_id = 0;

  bool operator==(const Unsubscribe&) const = default;
};

// A run of consecutive elements: bytes holds count × element_size bytes.
struct ElementRange {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
  Bytes bytes;

  bool operator==(const ElementRange&) const = default;
};

// One atomic commit to one pool. present_at_ns is the server-clock time at which the
// writer wants the state shown (0 = as soon as possible); `locked` sync mode uses it.
struct WriteBatch {
  std::uint32_t pool_id = 0;
  std::int64_t present_at_ns = 0;
  std::vector<ElementRange> ranges;

  bool operator==(const WriteBatch&) const = default;
};

struct WriteAck {
  std::uint32_t pool_id = 0;
  std::uint64_t version = 0;
  std::int64_t commit_time_ns = 0;

  bool operator==(const WriteAck&) const = default;
};

// Server → subscriber: the elements changed since the subscriber's last update, with
// their values as of `version`. Several commits may be coalesced into one update.
struct Update {
  std::uint32_t pool_id = 0;
  std::uint64_t version = 0;
  std::int64_t commit_time_ns = 0;
  std::int64_t present_at_ns = 0;
  std::uint32_t commits = 1;  // how many commits this update covers (>1: coalesced)
  std::vector<ElementRange> ranges;

  bool operator==(const Update&) const = default;
};

// The whole pool as of `version`: sent first on subscribe.
struct Snapshot {
  PoolInfo pool;
  std::int64_t commit_time_ns = 0;
  std::int64_t present_at_ns = 0;
  Bytes data;

  bool operator==(const Snapshot&) const = default;
};

// NTP-style clock exchange: t1 client send, t2 server receive, t3 server send; the
// client adds t4 on receipt. All times are nanoseconds on each side's steady clock.
struct ClockPing {
  std::int64_t t1 = 0;

  bool operator==(const ClockPing&) const = default;
};

struct ClockPong {
  std::int64_t t1 = 0;
  std::int64_t t2 = 0;
  std::int64_t t3 = 0;

  bool operator==(const ClockPong&) const = default;
};

// A frame barrier: each member reports the frame it is about to draw and the newest
// version it holds; when `expected` members of the group have arrived the server
// releases the frame to all of them with the version they all hold (the minimum
// reported) and a server-clock time at which to present it, so that the members
// draw the same state and swap together.
struct BarrierArrive {
  std::string group;
  std::uint64_t frame = 0;
  std::uint64_t version = 0;
  std::uint32_t expected = 0;

  bool operator==(const BarrierArrive&) const = default;
};

struct BarrierRelease {
  std::string group;
  std::uint64_t frame = 0;
  std::uint64_t version = 0;       // the minimum version the members reported
  std::int64_t present_at_ns = 0;  // server clock
  std::uint32_t members = 0;       // how many arrived before the release

  bool operator==(const BarrierRelease&) const = default;
};

// Client → server, instead of Subscribe when the client already holds a replica
// (after a reconnect): the server's history id and the version it holds. The reply
// is Resumed. history_id 0 (none known) always resumes with a full snapshot.
struct Resume {
  std::uint32_t pool_id = 0;
  std::uint64_t history_id = 0;
  std::uint64_t held_version = 0;

  bool operator==(const Resume&) const = default;
};

// Says explicitly what a resumed subscription starts with. Changes: `update` holds
// exactly the elements changed since held_version, with their values as of
// update.version (update.commits = how many commits that covers; no ranges when
// nothing changed). FullSnapshot: the server no longer has that history (or is
// another server run, or the held version is newer than its own), so `update`
// holds every element and commits is 0. Either way, pushed Updates follow.
enum class ResumeMode : std::uint8_t { Changes = 1, FullSnapshot = 2 };

struct Resumed {
  ResumeMode mode = ResumeMode::FullSnapshot;
  std::uint64_t history_id = 0;  // this server run's: send it back on the next Resume
  std::uint64_t held_version = 0;
  Update update;

  bool operator==(const Resumed&) const = default;
};

struct ErrorMessage {
  ErrorCode code = ErrorCode::Internal;
  std::string message;

  bool operator==(const ErrorMessage&) const = default;
};

struct Ack {
  bool operator==(const Ack&) const = default;
};
struct Bye {
  bool operator==(const Bye&) const = default;
};

// Client → server: the server's counters (aquapool-ctl stats). Any authenticated role.
struct StatsRequest {
  bool operator==(const StatsRequest&) const = default;
};

struct StatsEntry {
  std::string name;  // Prometheus style, e.g. aquapool_errors_total{code="timeout"}
  std::uint64_t value = 0;

  bool operator==(const StatsEntry&) const = default;
};

struct Stats {
  std::vector<StatsEntry> entries;

  bool operator==(const Stats&) const = default;
};

enum class MessageType : std::uint16_t {
  Challenge = 1,
  Handshake = 2,
  Welcome = 3,
  Allocate = 4,
  Attach = 5,
  PoolInfo = 6,
  ListPools = 7,
  PoolList = 8,
  Subscribe = 9,
  Unsubscribe = 10,
  WriteBatch = 11,
  WriteAck = 12,
  Update = 13,
  Snapshot = 14,
  ClockPing = 15,
  ClockPong = 16,
  BarrierArrive = 17,
  BarrierRelease = 18,
  Error = 19,
  Ack = 20,
  Bye = 21,
  StatsRequest = 22,
  Stats = 23,
  Resume = 24,
  Resumed = 25,
};

// The alternatives are in MessageType order, so index() + 1 is the wire type.
using Message = std::variant<Challenge, Handshake, Welcome, Allocate, Attach, PoolInfo, ListPools,
                             PoolList, Subscribe, Unsubscribe, WriteBatch, WriteAck, Update, Snapshot,
                             ClockPing, ClockPong, BarrierArrive, BarrierRelease, ErrorMessage, Ack,
                             Bye, StatsRequest, Stats, Resume, Resumed>;

MessageType type_of(const Message& message);
std::string_view message_type_name(MessageType type);

struct Envelope {
  std::uint32_t request_id = 0;
  Message message;

  bool operator==(const Envelope&) const = default;
};

}  // namespace aquapool::protocol
