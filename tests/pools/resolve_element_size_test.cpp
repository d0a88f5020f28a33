#include "pools/pool.hpp"

#include <gtest/gtest.h>

#include "pools/elements.hpp"

namespace aquapool::pools {
namespace {

using protocol::ErrorCode;

TEST(ResolveElementSizeTest, GoodShapesGiveTheEffectiveSize) {
  const PoolShapeLimits limits{.max_pool_bytes = 1024, .max_element_count = 16};
  const struct {
    PoolKind kind;
    std::uint32_t requested, count, expected;
  } cases[] = {
      {PoolKind::Projector, 0, 2, kProjectorElementSize},
      {PoolKind::Projector, kProjectorElementSize, 2, kProjectorElementSize},
      {PoolKind::Pipe, 0, 1, kPipeElementSize},
      {PoolKind::Sensor, kSensorElementSize, 13, kSensorElementSize},
      {PoolKind::Data, 0, 16, kDefaultDataElementSize},
      {PoolKind::Data, 4, 16, 4},
      {PoolKind::Data, 1024, 1, 1024},  // exactly the byte limit
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(kind_name(c.kind)) + " size " + std::to_string(c.requested) + " count " +
                 std::to_string(c.count));
    std::optional<protocol::Error> error;
    EXPECT_EQ(resolve_element_size(c.kind, c.requested, c.count, limits, error), c.expected);
    EXPECT_FALSE(error.has_value()) << error->message;
  }
}

TEST(ResolveElementSizeTest, BadShapesNameTheBadValue) {
  const PoolShapeLimits limits{.max_pool_bytes = 1024, .max_element_count = 16};
  const struct {
    PoolKind kind;
    std::uint32_t requested, count;
    ErrorCode code;
    const char* message;
  } cases[] = {
      {PoolKind::Projector, 64, 1, ErrorCode::WrongElementSize, "projector elements are 80 bytes, not 64"},
      {PoolKind::Pipe, 4, 1, ErrorCode::WrongElementSize, "pipe elements are 108 bytes, not 4"},
      {PoolKind::Sensor, 77, 1, ErrorCode::WrongElementSize, "sensor elements are 76 bytes, not 77"},
      {PoolKind::Data, 6, 1, ErrorCode::WrongElementSize, "data element size 6 is not a whole number of floats"},
      {PoolKind::Data, 4, 0, ErrorCode::InvalidArgument, "element count 0 is not in 1..16"},
      {PoolKind::Projector, 0, 17, ErrorCode::InvalidArgument, "element count 17 is not in 1..16"},
      {PoolKind::Data, 1028, 1, ErrorCode::LimitExceeded, "pool of 1028 bytes exceeds the limit of 1024 bytes"},
      {PoolKind::Projector, 0, 13, ErrorCode::LimitExceeded, "pool of 1040 bytes exceeds the limit of 1024 bytes"},
      // size × count would overflow 32 bits; the check must not wrap around.
      {PoolKind::Data, 0x80000000, 2, ErrorCode::LimitExceeded,
       "pool of 4294967296 bytes exceeds the limit of 1024 bytes"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.message);
    std::optional<protocol::Error> error;
    EXPECT_EQ(resolve_element_size(c.kind, c.requested, c.count, limits, error), 0u);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->code, c.code) << protocol::error_code_name(error->code);
    EXPECT_EQ(error->message, c.message);
  }
}

TEST(ResolveElementSizeTest, ClearsAnEarlierError) {
  std::optional<protocol::Error> error = protocol::Error{ErrorCode::Internal, "stale"};
  EXPECT_EQ(resolve_element_size(PoolKind::Data, 0, 1, {}, error), kDefaultDataElementSize);
  EXPECT_FALSE(error.has_value());
}

TEST(ResolveElementSizeTest, DefaultLimitsFitASnapshotInOneMessage) {
  // Header, pool info with the longest name, two times and the data's length.
  constexpr std::uint64_t overhead = protocol::kHeaderSize + 23 + protocol::kMaxNameLength + 8 + 8 + 4;
  EXPECT_LE(PoolShapeLimits{}.max_pool_bytes + overhead, protocol::kDefaultMaxMessageSize);
}

}  // namespace
}  // namespace aquapool::pools
