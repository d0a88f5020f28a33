#include "protocol/error.hpp"

#include <gtest/gtest.h>

namespace aquapool::protocol {
namespace {

TEST(ErrorTest, CodesHaveStableNames) {
  EXPECT_EQ(error_code_name(ErrorCode::BadMagic), "bad_magic");
  EXPECT_EQ(error_code_name(ErrorCode::MessageTooLarge), "message_too_large");
  EXPECT_EQ(error_code_name(ErrorCode::IndexOutOfRange), "index_out_of_range");
  EXPECT_EQ(error_code_name(static_cast<ErrorCode>(4242)), "unknown_error_code");
}

TEST(ErrorTest, ProtocolErrorKeepsTheCodeAndPrefixesItsName) {
  const ProtocolError error(ErrorCode::WrongElementSize, "pipe element is 3 bytes, expected 108");
  EXPECT_EQ(error.code(), ErrorCode::WrongElementSize);
  EXPECT_STREQ(error.what(), "wrong_element_size: pipe element is 3 bytes, expected 108");
}

}  // namespace
}  // namespace aquapool::protocol
