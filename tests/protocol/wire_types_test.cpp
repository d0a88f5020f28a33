// The wire type numbers as docs/PROTOCOL.md lists them, written out here rather than
// taken from MessageType, so that renumbering the enum (or reordering the variant)
// fails this test instead of silently changing the wire.

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "protocol/codec.hpp"
#include "sample_messages.hpp"

namespace aquapool::protocol {
namespace {

const std::map<std::string, unsigned> kDocumentedTypes = {
    {"Challenge", 1},      {"Handshake", 2},     {"Welcome", 3},        {"Allocate", 4},   {"Attach", 5},
    {"PoolInfo", 6},       {"ListPools", 7},     {"PoolList", 8},       {"Subscribe", 9},  {"Unsubscribe", 10},
    {"WriteBatch", 11},    {"WriteAck", 12},     {"Update", 13},        {"Snapshot", 14},  {"ClockPing", 15},
    {"ClockPong", 16},     {"BarrierArrive", 17}, {"BarrierRelease", 18}, {"Error", 19},   {"Ack", 20},
    {"Bye", 21},           {"StatsRequest", 22}, {"Stats", 23},         {"Resume", 24},    {"Resumed", 25},
};

unsigned wire_type(const Bytes& frame) {
  return std::to_integer<unsigned>(frame[6]) | std::to_integer<unsigned>(frame[7]) << 8;
}

TEST(WireTypesTest, EveryMessageGoesOutWithItsDocumentedNumber) {
  std::map<std::string, unsigned> seen;
  for (const auto& envelope : samples::all_messages()) {
    const std::string name(message_type_name(type_of(envelope.message)));
    const unsigned type = wire_type(encode(envelope));
    ASSERT_TRUE(kDocumentedTypes.contains(name)) << name << " is not in docs/PROTOCOL.md's table";
    EXPECT_EQ(type, kDocumentedTypes.at(name)) << name;
    seen[name] = type;
  }
  EXPECT_EQ(seen, kDocumentedTypes) << "the samples cover every documented type, each with its number";
}

TEST(WireTypesTest, EachDocumentedNumberDecodesToItsMessage) {
  for (const auto& envelope : samples::all_messages()) {
    Bytes frame = encode(envelope);
    const DecodeResult result = decode_exact(frame);
    ASSERT_EQ(result.status, DecodeStatus::Good) << result.error.message;
    EXPECT_EQ(kDocumentedTypes.at(std::string(message_type_name(type_of(result.envelope.message)))), wire_type(frame));
  }
}

TEST(WireTypesTest, AnUndocumentedNumberIsUnknown) {
  for (const unsigned type : {0u, 26u, 0xffffu}) {
    Bytes frame = encode({1, Ack{}});
    frame[6] = static_cast<std::byte>(type & 0xffu);
    frame[7] = static_cast<std::byte>(type >> 8);
    const DecodeResult result = decode_exact(frame);
    EXPECT_EQ(result.status, DecodeStatus::Bad) << type;
    EXPECT_EQ(result.error.code, ErrorCode::UnknownType) << type;
    EXPECT_EQ(message_type_name(static_cast<MessageType>(type)), "Unknown") << type;
  }
}

}  // namespace
}  // namespace aquapool::protocol
