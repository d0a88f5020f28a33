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
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "protocol/clock_domain.hpp"
#include "protocol/error.hpp"

namespace aquapool::protocol {

inline constexpr std::uint32_t kMagic = 0x4c505141;  // bytes 'A' 'Q' 'P' 'L'
inline constexpr std::uint16_t kProtocolVersion = 4;  // 2: Stats values are f64; 3: ClockPong names its clock; 4: Welcome gives the idle timeout
inline constexpr std::size_t kHeaderSize = 16;
inline constexpr std::uint32_t kDefaultMaxMessageSize = 1u << 20;
inline constexpr std::size_t kMaxNameLength = 128;
inline constexpr std::size_t kNonceSize = 32;
inline constexpr std::size_t kProofSize = 32;  // HMAC-SHA256

using Nonce = std::array<std::uint8_t, kNonceSize>;
using Proof = std::array<std::uint8_t, kProofSize>;
using Bytes = std::vector<std::byte>;

enum class PoolKind : std::uint8_t { Projector = 1, Pipe = 2, Sensor = 3, Data = 4 };

// The wire type numbers (docs/PROTOCOL.md). Each message struct below names its own
// (kType) and its name in logs (kName); Message lists the structs in this order, and
// a static_assert after it holds the two together.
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

// Server → client, first thing on every connection: a fresh nonce the client must
// sign. A fresh nonce per connection is what makes a recorded handshake useless.
struct Challenge {
  static constexpr MessageType kType = MessageType::Challenge;
  static constexpr std::string_view kName = "Challenge";
  Nonce server_nonce{};
  std::string server_name;

  bool operator==(const Challenge&) const = default;
};

// Client → server. proof = HMAC-SHA256(token, "aquapool-client" | server_nonce |
// client_nonce | client_name | role); the token itself never crosses the wire.
struct Handshake {
  static constexpr MessageType kType = MessageType::Handshake;
  static constexpr std::string_view kName = "Handshake";
  std::string client_name;
  std::string role;
  Nonce client_nonce{};
  Proof proof{};

  bool operator==(const Handshake&) const = default;
};

// Server → client. server_proof = HMAC-SHA256(token, "aquapool-server" | client_nonce |
// server_nonce) lets the client know it reached a server holding the same secret.
struct Welcome {
  static constexpr MessageType kType = MessageType::Welcome;
  static constexpr std::string_view kName = "Welcome";
  std::uint64_t session_id = 0;
  Proof server_proof{};
  // How long the server lets a client send nothing before it closes the connection;
  // the client keeps it alive within that. 0: never.
  std::uint32_t idle_timeout_ms = 0;

  bool operator==(const Welcome&) const = default;
};

// element_size 0 asks for the kind's fixed size; data pools may choose any size that
// is a positive multiple of 4 (a block of floats).
struct Allocate {
  static constexpr MessageType kType = MessageType::Allocate;
  static constexpr std::string_view kName = "Allocate";
  std::string name;
  PoolKind kind = PoolKind::Data;
  std::uint32_t element_count = 0;
  std::uint32_t element_size = 0;

  bool operator==(const Allocate&) const = default;
};

struct Attach {
  static constexpr MessageType kType = MessageType::Attach;
  static constexpr std::string_view kName = "Attach";
  std::string name;

  bool operator==(const Attach&) const = default;
};

struct PoolInfo {
  static constexpr MessageType kType = MessageType::PoolInfo;
  static constexpr std::string_view kName = "PoolInfo";
  std::uint32_t pool_id = 0;
  std::string name;
  PoolKind kind = PoolKind::Data;
  std::uint32_t element_size = 0;
  std::uint32_t element_count = 0;
  std::uint64_t version = 0;

  bool operator==(const PoolInfo&) const = default;
};

struct ListPools {
  static constexpr MessageType kType = MessageType::ListPools;
  static constexpr std::string_view kName = "ListPools";
  bool operator==(const ListPools&) const = default;
};

struct PoolList {
  static constexpr MessageType kType = MessageType::PoolList;
  static constexpr std::string_view kName = "PoolList";
  std::vector<PoolInfo> pools;

  bool operator==(const PoolList&) const = default;
};

struct Subscribe {
  static constexpr MessageType kType = MessageType::Subscribe;
  static constexpr std::string_view kName = "Subscribe";
  std::uint32_t pool_id = 0;

  bool operator==(const Subscribe&) const = default;
};

struct Unsubscribe {
  static constexpr MessageType kType = MessageType::Unsubscribe;
  static constexpr std::string_view kName = "Unsubscribe";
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
  static constexpr MessageType kType = MessageType::WriteBatch;
  static constexpr std::string_view kName = "WriteBatch";
  std::uint32_t pool_id = 0;
  std::int64_t present_at_ns = 0;
  std::vector<ElementRange> ranges;

  bool operator==(const WriteBatch&) const = default;
};

struct WriteAck {
  static constexpr MessageType kType = MessageType::WriteAck;
  static constexpr std::string_view kName = "WriteAck";
  std::uint32_t pool_id = 0;
  std::uint64_t version = 0;
  std::int64_t commit_time_ns = 0;

  bool operator==(const WriteAck&) const = default;
};

// Server → subscriber: the elements changed since the subscriber's last update, with
// their values as of `version`. Several commits may be coalesced into one update.
struct Update {
  static constexpr MessageType kType = MessageType::Update;
  static constexpr std::string_view kName = "Update";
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
  static constexpr MessageType kType = MessageType::Snapshot;
  static constexpr std::string_view kName = "Snapshot";
  PoolInfo pool;
  std::int64_t commit_time_ns = 0;
  std::int64_t present_at_ns = 0;
  Bytes data;

  bool operator==(const Snapshot&) const = default;
};

// NTP-style clock exchange: t1 client send, t2 server receive, t3 server send; the
// client adds t4 on receipt. All times are nanoseconds on each side's steady clock.
struct ClockPing {
  static constexpr MessageType kType = MessageType::ClockPing;
  static constexpr std::string_view kName = "ClockPing";
  std::int64_t t1 = 0;

  bool operator==(const ClockPing&) const = default;
};

struct ClockPong {
  static constexpr MessageType kType = MessageType::ClockPong;
  static constexpr std::string_view kName = "ClockPong";
  std::int64_t t1 = 0;
  std::int64_t t2 = 0;
  std::int64_t t3 = 0;
  // The server's clock (clock_domain.hpp): a client on the same clock takes the
  // offset as exactly 0 instead of estimating it.
  ClockDomain clock_domain{};

  bool operator==(const ClockPong&) const = default;
};

// A frame barrier: each member reports the frame it is about to draw and the newest
// version it holds; when `expected` members of the group have arrived the server
// releases the frame to all of them with the version they all hold (the minimum
// reported) and a server-clock time at which to present it, so that the members
// draw the same state and swap together.
struct BarrierArrive {
  static constexpr MessageType kType = MessageType::BarrierArrive;
  static constexpr std::string_view kName = "BarrierArrive";
  std::string group;
  std::uint64_t frame = 0;
  std::uint64_t version = 0;
  std::uint32_t expected = 0;

  bool operator==(const BarrierArrive&) const = default;
};

struct BarrierRelease {
  static constexpr MessageType kType = MessageType::BarrierRelease;
  static constexpr std::string_view kName = "BarrierRelease";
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
  static constexpr MessageType kType = MessageType::Resume;
  static constexpr std::string_view kName = "Resume";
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
  static constexpr MessageType kType = MessageType::Resumed;
  static constexpr std::string_view kName = "Resumed";
  ResumeMode mode = ResumeMode::FullSnapshot;
  std::uint64_t history_id = 0;  // this server run's: send it back on the next Resume
  std::uint64_t held_version = 0;
  Update update;

  bool operator==(const Resumed&) const = default;
};

struct ErrorMessage {
  static constexpr MessageType kType = MessageType::Error;
  static constexpr std::string_view kName = "Error";
  ErrorCode code = ErrorCode::Internal;
  std::string message;

  bool operator==(const ErrorMessage&) const = default;
};

struct Ack {
  static constexpr MessageType kType = MessageType::Ack;
  static constexpr std::string_view kName = "Ack";
  bool operator==(const Ack&) const = default;
};
struct Bye {
  static constexpr MessageType kType = MessageType::Bye;
  static constexpr std::string_view kName = "Bye";
  bool operator==(const Bye&) const = default;
};

// Client → server: the server's counters (aquapool-ctl stats). Any authenticated role.
struct StatsRequest {
  static constexpr MessageType kType = MessageType::StatsRequest;
  static constexpr std::string_view kName = "StatsRequest";
  bool operator==(const StatsRequest&) const = default;
};

struct StatsEntry {
  std::string name;  // Prometheus style, e.g. aquapool_errors_total{code="timeout"}
  // In the metric's base unit (seconds, bytes), so a time is not rounded to zero and a
  // reader needs no per-metric scale; counts up to 2^53 stay exact.
  double value = 0;

  bool operator==(const StatsEntry&) const = default;
};

struct Stats {
  static constexpr MessageType kType = MessageType::Stats;
  static constexpr std::string_view kName = "Stats";
  std::vector<StatsEntry> entries;

  bool operator==(const Stats&) const = default;
};


// The alternatives are in MessageType order, so index() + 1 is the wire type.
using Message = std::variant<Challenge, Handshake, Welcome, Allocate, Attach, PoolInfo, ListPools,
                             PoolList, Subscribe, Unsubscribe, WriteBatch, WriteAck, Update, Snapshot,
                             ClockPing, ClockPong, BarrierArrive, BarrierRelease, ErrorMessage, Ack,
                             Bye, StatsRequest, Stats, Resume, Resumed>;

namespace detail {
template <std::size_t... I>
constexpr bool alternatives_in_wire_order(std::index_sequence<I...>) {
  return ((std::variant_alternative_t<I, Message>::kType == static_cast<MessageType>(I + 1)) && ...);
}
}  // namespace detail
static_assert(detail::alternatives_in_wire_order(std::make_index_sequence<std::variant_size_v<Message>>{}),
              "Message must list each struct at the index its kType names, minus one");
static_assert(std::variant_size_v<Message> == static_cast<std::size_t>(MessageType::Resumed),
              "every MessageType has its struct in Message");

MessageType type_of(const Message& message);
std::string_view message_type_name(MessageType type);

struct Envelope {
  std::uint32_t request_id = 0;
  Message message;

  bool operator==(const Envelope&) const = default;
};

}  // namespace aquapool::protocol
