#include "protocol/codec.hpp"

#include <gtest/gtest.h>

#include "sample_messages.hpp"

namespace aquapool::protocol {
namespace {

TEST(StreamDecodeTest, TwoMessagesBackToBackDecodeOneAfterTheOther) {
  const Envelope first{1, WriteBatch{2, 3, {{0, 1, Bytes(4, std::byte{9})}}}};
  const Envelope second{2, ClockPing{42}};
  Bytes stream = encode(first);
  const std::size_t first_size = stream.size();
  encode(second, stream);

  const DecodeResult a = decode(stream);
  ASSERT_EQ(a.status, DecodeStatus::Good) << a.error.message;
  EXPECT_EQ(a.consumed, first_size);
  EXPECT_EQ(a.envelope, first);

  const DecodeResult b = decode(std::span(stream).subspan(a.consumed));
  ASSERT_EQ(b.status, DecodeStatus::Good) << b.error.message;
  EXPECT_EQ(b.consumed, stream.size() - first_size);
  EXPECT_EQ(b.envelope, second);
}

TEST(StreamDecodeTest, EmptyInputNeedsMore) { EXPECT_EQ(decode({}).status, DecodeStatus::NeedMore); }

// Whatever the split of a message across reads, every proper prefix answers need-more
// and the whole message answers good.
TEST(StreamDecodeTest, ByteAtATimeNeedsMoreUntilComplete) {
  for (const auto& envelope : samples::all_messages()) {
    SCOPED_TRACE(std::string(message_type_name(type_of(envelope.message))));
    Bytes wire = encode(envelope);
    const std::size_t size = wire.size();
    encode({9, Bye{}}, wire);  // what follows in the stream must not change the answer
    for (std::size_t n = 0; n < size; ++n) {
      const DecodeResult partial = decode(std::span(wire).first(n));
      ASSERT_EQ(partial.status, DecodeStatus::NeedMore) << "after " << n << " of " << size << " bytes";
    }
    const DecodeResult whole = decode(std::span(wire).first(size));
    ASSERT_EQ(whole.status, DecodeStatus::Good) << whole.error.message;
    EXPECT_EQ(whole.consumed, size);
    EXPECT_EQ(whole.envelope, envelope);

    const DecodeResult with_next = decode(wire);
    ASSERT_EQ(with_next.status, DecodeStatus::Good) << with_next.error.message;
    EXPECT_EQ(with_next.consumed, size);
  }
}

TEST(StreamDecodeTest, DecodeExactRejectsBytesAfterTheMessage) {
  Bytes wire = encode({1, Ack{}});
  encode({2, Ack{}}, wire);
  const DecodeResult result = decode_exact(wire);
  ASSERT_EQ(result.status, DecodeStatus::Bad);
  EXPECT_EQ(result.error.code, ErrorCode::MalformedPayload);
  EXPECT_EQ(result.error.message, "16 bytes follow the message");
}

}  // namespace
}  // namespace aquapool::protocol
