#include "protocol/codec.hpp"

#include <limits>

#include <gtest/gtest.h>

#include "raw_frame.hpp"

namespace aquapool::protocol {
namespace {

using testing::header_bytes;
using testing::raw_frame;
using testing::RawHeader;

Bytes chars(std::string_view text) {
  const auto bytes = std::as_bytes(std::span(text.data(), text.size()));
  return Bytes(bytes.begin(), bytes.end());
}

constexpr auto u16 = [](unsigned v) { return static_cast<std::uint16_t>(v); };
constexpr auto u32 = [](std::uint64_t v) { return static_cast<std::uint32_t>(v); };

struct Case {
  const char* name;
  Bytes input;
  ErrorCode code;
  std::string message;
  DecodeLimits limits{};
};

// Each input is a stream prefix that `decode` must reject outright: none of them may
// answer need-more, however many bytes might follow.
std::vector<Case> stream_cases() {
  return {
      {"garbage from the first byte", chars("G"), ErrorCode::BadMagic,
       "the stream does not start with the AQPL magic"},
      {"garbage at the fourth byte", chars("AQPX"), ErrorCode::BadMagic,
       "the stream does not start with the AQPL magic"},
      {"an HTTP request", chars("GET / HTTP/1.1\r\n\r\n"), ErrorCode::BadMagic,
       "the stream does not start with the AQPL magic"},
      {"whole header, wrong magic", header_bytes({.magic = 0x12345678, .type = 20}), ErrorCode::BadMagic,
       "the stream does not start with the AQPL magic"},
      {"version 1 (Stats as u64)", header_bytes({.version = 1, .type = 20}), ErrorCode::UnsupportedVersion,
       "protocol version 1 is not supported (this side speaks 4)"},
      {"version 2 (ClockPong without its clock)", header_bytes({.version = 2, .type = 20}),
       ErrorCode::UnsupportedVersion, "protocol version 2 is not supported (this side speaks 4)"},
      {"version 3 (Welcome without the idle timeout)", header_bytes({.version = 3, .type = 3}),
       ErrorCode::UnsupportedVersion, "protocol version 3 is not supported (this side speaks 4)"},
      {"version 5", header_bytes({.version = 5, .type = 20}), ErrorCode::UnsupportedVersion,
       "protocol version 5 is not supported (this side speaks 4)"},
      {"version 0", header_bytes({.version = 0, .type = 20}), ErrorCode::UnsupportedVersion,
       "protocol version 0 is not supported (this side speaks 4)"},
      {"2 GiB payload, header only", header_bytes({.type = 11, .payload_length = 1u << 31}),
       ErrorCode::MessageTooLarge, "message of 2147483664 bytes exceeds the limit of 1048576",
       DecodeLimits{.max_message_size = 1u << 20}},
      {"one byte over a small limit", header_bytes({.type = 11, .payload_length = 85}), ErrorCode::MessageTooLarge,
       "message of 101 bytes exceeds the limit of 100", DecodeLimits{.max_message_size = 100}},
      {"largest payload length", header_bytes({.type = 11, .payload_length = 0xffffffff}),
       ErrorCode::MessageTooLarge, "message of 4294967311 bytes exceeds the limit of 1048576"},
      {"type 0, header only", header_bytes({.type = 0, .payload_length = 4}), ErrorCode::UnknownType,
       "message type 0 is unknown"},
      {"type 26, header only", header_bytes({.type = 26}), ErrorCode::UnknownType, "message type 26 is unknown"},
      {"type 65535, header only", header_bytes({.type = 0xffff}), ErrorCode::UnknownType,
       "message type 65535 is unknown"},
      {"string length past the end", raw_frame(MessageType::Attach, [](ByteWriter& w) {
         w.integer(u16(10));
         w.raw(chars("abc"));
       }),
       ErrorCode::MalformedPayload, "Attach: pool name needs 10 bytes, 3 left"},
      {"string longer than the name limit", raw_frame(MessageType::Attach, [](ByteWriter& w) {
         w.string(std::string(kMaxNameLength + 1, 'x'));
       }),
       ErrorCode::MalformedPayload, "Attach: pool name is 129 bytes, longer than the limit of 128"},
      {"error text longer than its limit", raw_frame(MessageType::Error, [](ByteWriter& w) {
         w.integer(u16(28));
         w.string(std::string(4097, 'x'));
       }),
       ErrorCode::MalformedPayload, "Error: error message is 4097 bytes, longer than the limit of 4096"},
      {"pool count past the bytes left", raw_frame(MessageType::PoolList, [](ByteWriter& w) {
         w.integer(u32(2));
         w.raw(Bytes(23));
       }),
       ErrorCode::MalformedPayload, "PoolList: pool count claims 2 items but only 23 bytes are left"},
      {"range count past the bytes left", raw_frame(MessageType::Update, [](ByteWriter& w) {
         w.integer(u32(1));          // pool id
         w.integer(std::uint64_t{2});  // version
         w.integer(std::int64_t{3});   // commit time
         w.integer(std::int64_t{4});   // present-at time
         w.integer(u32(1));          // commits
         w.integer(u32(3));          // range count
         w.raw(Bytes(24));
       }),
       ErrorCode::MalformedPayload, "Update: range count claims 3 items but only 24 bytes are left"},
      {"range bytes past the end", raw_frame(MessageType::WriteBatch, [](ByteWriter& w) {
         w.integer(u32(1));
         w.integer(std::int64_t{0});
         w.integer(u32(1));    // one range
         w.integer(u32(0));    // first
         w.integer(u32(1));    // count
         w.integer(u32(100));  // byte length
         w.raw(Bytes(10));
       }),
       ErrorCode::MalformedPayload, "WriteBatch: range bytes needs 100 bytes, 10 left"},
      {"snapshot data past the end", raw_frame(MessageType::Snapshot, [](ByteWriter& w) {
         w.integer(u32(1));
         w.string("scene");
         w.integer(std::uint8_t{4});
         w.integer(u32(4));
         w.integer(u32(1));
         w.integer(std::uint64_t{1});
         w.integer(std::int64_t{0});
         w.integer(std::int64_t{0});
         w.integer(u32(8));
         w.raw(Bytes(4));
       }),
       ErrorCode::MalformedPayload, "Snapshot: snapshot data needs 8 bytes, 4 left"},
      {"trailing bytes in the payload", raw_frame(MessageType::Subscribe, [](ByteWriter& w) {
         w.integer(u32(3));
         w.integer(u16(0));
       }),
       ErrorCode::MalformedPayload, "Subscribe: 2 unexpected bytes after the payload"},
      {"payload where none belongs", raw_frame(MessageType::Ack, [](ByteWriter& w) { w.integer(std::uint8_t{0}); }),
       ErrorCode::MalformedPayload, "Ack: 1 unexpected bytes after the payload"},
      {"pool kind 7", raw_frame(MessageType::Allocate, [](ByteWriter& w) {
         w.string("scene");
         w.integer(std::uint8_t{7});
         w.integer(u32(1));
         w.integer(u32(0));
       }),
       ErrorCode::MalformedPayload, "Allocate: pool kind 7 is not one of 1..4"},
      {"pool kind 0", raw_frame(MessageType::PoolInfo, [](ByteWriter& w) {
         w.integer(u32(1));
         w.string("scene");
         w.integer(std::uint8_t{0});
         w.integer(u32(4));
         w.integer(u32(1));
         w.integer(std::uint64_t{0});
       }),
       ErrorCode::MalformedPayload, "PoolInfo: pool kind 0 is not one of 1..4"},
      {"resume mode 3", raw_frame(MessageType::Resumed, [](ByteWriter& w) {
         w.integer(std::uint8_t{3});
         w.integer(std::uint64_t{1});
         w.integer(std::uint64_t{1});
       }),
       ErrorCode::MalformedPayload, "Resumed: resume mode 3 is not 1 or 2"},
      {"a stats value that is NaN", raw_frame(MessageType::Stats, [](ByteWriter& w) {
         w.integer(u32(1));
         w.string("aquapool_commits_total");
         w.f64(std::numeric_limits<double>::quiet_NaN());
       }),
       ErrorCode::MalformedPayload, "Stats: stats value of aquapool_commits_total is not finite"},
      {"a stats value that is infinite", raw_frame(MessageType::Stats, [](ByteWriter& w) {
         w.integer(u32(1));
         w.string("aquapool_restore_seconds");
         w.f64(-std::numeric_limits<double>::infinity());
       }),
       ErrorCode::MalformedPayload, "Stats: stats value of aquapool_restore_seconds is not finite"},
      {"fixed-size field cut short", raw_frame(MessageType::Welcome, [](ByteWriter& w) {
         w.integer(std::uint64_t{1});
         w.raw(Bytes(8));
       }),
       ErrorCode::MalformedPayload, "Welcome: server proof needs 32 bytes, 8 left"},
      {"a welcome without its idle timeout", raw_frame(MessageType::Welcome, [](ByteWriter& w) {
         w.integer(std::uint64_t{1});
         w.raw(Bytes(32));
       }),
       ErrorCode::MalformedPayload, "Welcome: idle timeout needs 4 bytes, 0 left"},
      {"empty payload for a clock ping", raw_frame(MessageType::ClockPing, [](ByteWriter&) {}),
       ErrorCode::MalformedPayload, "ClockPing: t1 needs 8 bytes, 0 left"},
  };
}

TEST(MalformedDecodeTest, EachClassHasItsOwnCodeAndNamesTheField) {
  for (const auto& c : stream_cases()) {
    SCOPED_TRACE(c.name);
    const DecodeResult result = decode(c.input, c.limits);
    ASSERT_EQ(result.status, DecodeStatus::Bad);
    EXPECT_EQ(result.error.code, c.code) << error_code_name(result.error.code);
    EXPECT_EQ(result.error.message, c.message);
  }
}

TEST(MalformedDecodeTest, DecodeExactAgreesWithDecodeOnCompleteInputs) {
  for (const auto& c : stream_cases()) {
    SCOPED_TRACE(c.name);
    const DecodeResult result = decode_exact(c.input, c.limits);
    ASSERT_EQ(result.status, DecodeStatus::Bad);
    EXPECT_EQ(result.error.code, c.code) << error_code_name(result.error.code);
  }
}

TEST(MalformedDecodeTest, DecodeExactCallsShortInputsTruncated) {
  const Bytes wire = encode({1, Subscribe{7}});
  const Case cases[] = {
      {"nothing", {}, ErrorCode::TruncatedHeader, "header needs 16 bytes, got 0"},
      {"magic only", Bytes(wire.begin(), wire.begin() + 4), ErrorCode::TruncatedHeader,
       "header needs 16 bytes, got 4"},
      {"15 bytes", Bytes(wire.begin(), wire.begin() + 15), ErrorCode::TruncatedHeader,
       "header needs 16 bytes, got 15"},
      {"header only", Bytes(wire.begin(), wire.begin() + 16), ErrorCode::TruncatedPayload,
       "payload needs 4 bytes, got 0"},
      {"one byte short", Bytes(wire.begin(), wire.end() - 1), ErrorCode::TruncatedPayload,
       "payload needs 4 bytes, got 3"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(decode(c.input).status, DecodeStatus::NeedMore);
    const DecodeResult result = decode_exact(c.input);
    ASSERT_EQ(result.status, DecodeStatus::Bad);
    EXPECT_EQ(result.error.code, c.code) << error_code_name(result.error.code);
    EXPECT_EQ(result.error.message, c.message);
  }
}

TEST(MalformedDecodeTest, MessageExactlyAtTheLimitIsAccepted) {
  const DecodeLimits limits{.max_message_size = 100};
  EXPECT_EQ(decode(header_bytes({.type = 11, .payload_length = 84}), limits).status, DecodeStatus::NeedMore);

  // A snapshot's payload is its pool info (23 bytes), two times and the data's length.
  constexpr std::size_t kSnapshotOverhead = kHeaderSize + 23 + 8 + 8 + 4;
  const Envelope at_limit{1, Snapshot{{}, 0, 0, Bytes(100 - kSnapshotOverhead)}};
  const Bytes wire = encode(at_limit);
  ASSERT_EQ(wire.size(), 100u);
  const DecodeResult result = decode_exact(wire, limits);
  ASSERT_EQ(result.status, DecodeStatus::Good) << result.error.message;
  EXPECT_EQ(result.envelope, at_limit);
}

// Without the count check against the bytes left, these would ask for room for four
// billion ranges (or pools) before noticing the payload is a dozen bytes long.
TEST(MalformedDecodeTest, HugeItemCountsInSmallPayloadsAreRejectedBeforeAllocating) {
  const Case cases[] = {
      {"range count", raw_frame(MessageType::WriteBatch, [](ByteWriter& w) {
         w.integer(u32(1));
         w.integer(std::int64_t{0});
         w.integer(u32(0xffffffff));
       }),
       ErrorCode::MalformedPayload, "WriteBatch: range count claims 4294967295 items but only 0 bytes are left"},
      {"pool count", raw_frame(MessageType::PoolList, [](ByteWriter& w) {
         w.integer(u32(0x10000000));
         w.raw(Bytes(12));
       }),
       ErrorCode::MalformedPayload, "PoolList: pool count claims 268435456 items but only 12 bytes are left"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const DecodeResult result = decode(c.input);
    ASSERT_EQ(result.status, DecodeStatus::Bad);
    EXPECT_EQ(result.error.code, c.code);
    EXPECT_EQ(result.error.message, c.message);
  }
}

}  // namespace
}  // namespace aquapool::protocol
