#include "protocol/codec.hpp"

#include <gtest/gtest.h>

#include <set>

#include "sample_messages.hpp"

namespace aquapool::protocol {
namespace {

Bytes bytes_of(std::initializer_list<unsigned> values) {
  Bytes out;
  for (unsigned v : values) out.push_back(static_cast<std::byte>(v));
  return out;
}

TEST(CodecRoundTripTest, SamplesCoverEveryMessageType) {
  std::set<std::size_t> seen;
  for (const auto& envelope : samples::all_messages()) seen.insert(envelope.message.index());
  EXPECT_EQ(seen.size(), std::variant_size_v<Message>);
}

TEST(CodecRoundTripTest, EveryMessageTypeDecodesToWhatWasEncoded) {
  for (const auto& envelope : samples::all_messages()) {
    const auto type = type_of(envelope.message);
    SCOPED_TRACE(std::string(message_type_name(type)));
    const Bytes wire = encode(envelope);

    const DecodeResult result = decode_exact(wire);
    ASSERT_EQ(result.status, DecodeStatus::Good) << result.error.message;
    EXPECT_EQ(result.consumed, wire.size());
    EXPECT_EQ(type_of(result.envelope.message), type);
    EXPECT_EQ(result.envelope, envelope);
    EXPECT_EQ(encode(result.envelope), wire);
  }
}

TEST(CodecRoundTripTest, EmptyContainersAndLongestNamesRoundTrip) {
  const std::string longest(kMaxNameLength, 'n');
  const std::vector<Envelope> cases = {
      {1, PoolList{}},
      {2, WriteBatch{1, 0, {}}},
      {3, Update{1, 2, 3, 4, 1, {{0, 0, {}}}}},
      {4, Attach{longest}},
      {5, Challenge{{}, ""}},
      // A code this side does not know still travels: the peer may be newer.
      {6, ErrorMessage{static_cast<ErrorCode>(4242), ""}},
  };
  for (const auto& envelope : cases) {
    SCOPED_TRACE(std::string(message_type_name(type_of(envelope.message))));
    const DecodeResult result = decode_exact(encode(envelope));
    ASSERT_EQ(result.status, DecodeStatus::Good) << result.error.message;
    EXPECT_EQ(result.envelope, envelope);
  }
}

// Pins the frame layout of messages.hpp: little-endian, "AQPL" first.
TEST(CodecRoundTripTest, SubscribeHasTheDocumentedBytes) {
  const Bytes wire = encode({0x0a0b0c0d, Subscribe{0x01020304}});
  const Bytes expected = bytes_of({'A', 'Q', 'P', 'L',    // magic
                                   4, 0,                  // version
                                   9, 0,                  // type Subscribe
                                   0x0d, 0x0c, 0x0b, 0x0a,  // request id
                                   4, 0, 0, 0,            // payload length
                                   0x04, 0x03, 0x02, 0x01});
  EXPECT_EQ(wire, expected);
}

TEST(CodecRoundTripTest, EncodeAppendsToExistingBytes) {
  Bytes out = bytes_of({0xee});
  encode({1, Ack{}}, out);
  ASSERT_EQ(out.size(), 1 + kHeaderSize);
  EXPECT_EQ(out[0], std::byte{0xee});
  const DecodeResult result = decode_exact(std::span(out).subspan(1));
  ASSERT_EQ(result.status, DecodeStatus::Good) << result.error.message;
  EXPECT_EQ(result.envelope, (Envelope{1, Ack{}}));
}

}  // namespace
}  // namespace aquapool::protocol
