#include "server/pool_shape.hpp"

#include <algorithm>
#include <string>

#include "pools/pool.hpp"

namespace aquapool::server {
namespace {

// Bytes of an Update or Snapshot around its element data: frame header, the fixed
// fields, a PoolInfo with the longest name, the range count; generous on purpose.
constexpr std::uint64_t kMessageOverhead = protocol::kHeaderSize + 64 + protocol::kMaxNameLength + 64;
constexpr std::uint64_t kRangeOverhead = 12;  // first, count, blob length

}  // namespace

std::uint32_t resolve_pool_shape(protocol::PoolKind kind, std::uint32_t element_size, std::uint32_t element_count,
                                 std::uint32_t max_message_size, std::optional<protocol::Error>& error) {
  pools::PoolShapeLimits limits;
  limits.max_pool_bytes = max_message_size > kMessageOverhead ? max_message_size - kMessageOverhead : 0;
  const std::uint32_t size = pools::resolve_element_size(kind, element_size, element_count, limits, error);
  if (error) return 0;
  const std::uint64_t alternate = (std::uint64_t{element_count} + 1) / 2;
  const std::uint64_t worst_update =
      kMessageOverhead + std::max(std::uint64_t{element_count} * size, alternate * (kRangeOverhead + size));
  if (worst_update > max_message_size) {
    error = protocol::Error{protocol::ErrorCode::LimitExceeded,
                            "pool of " + std::to_string(element_count) + " elements of " + std::to_string(size) +
                                " bytes needs updates of up to " + std::to_string(worst_update) +
                                " bytes, more than the max message size of " + std::to_string(max_message_size)};
    return 0;
  }
  return size;
}

}  // namespace aquapool::server
