// Nonces and proofs as hex in JSON: lowercase out, either case in, and nothing for a
// string that is not exactly the digits of N bytes.

#include "protocol/hex.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "protocol/auth_proof.hpp"

namespace aquapool::protocol {
namespace {

TEST(HexTest, BytesGoOutAsLowercaseDigitsAndComeBackInEitherCase) {
  const std::vector<std::uint8_t> bytes{0x00, 0x0f, 0xa5, 0xff};
  EXPECT_EQ(to_hex(bytes), "000fa5ff");
  const auto back = from_hex<4>("000FA5ff");
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(std::vector<std::uint8_t>(back->begin(), back->end()), bytes);
  const auto nonce = fresh_nonce();
  EXPECT_EQ(from_hex<kNonceSize>(to_hex(nonce)), nonce);
}

TEST(HexTest, AnythingButExactlyTheDigitsOfNBytesIsRefused) {
  const struct {
    const char* what;
    const char* text;
  } cases[] = {
      {"empty", ""},
      {"one digit short", "000fa5f"},
      {"one byte long", "000fa5ff00"},
      {"a non-digit", "000fa5fg"},
      {"a space", "000fa5 f"},
      {"a sign", "-00fa5ff"},
  };
  for (const auto& c : cases) EXPECT_FALSE(from_hex<4>(c.text).has_value()) << c.what;
}

TEST(HexTest, FreshNoncesDoNotRepeat) {
  EXPECT_NE(fresh_nonce(), fresh_nonce());
}

}  // namespace
}  // namespace aquapool::protocol
