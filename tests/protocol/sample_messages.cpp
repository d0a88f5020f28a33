#include "sample_messages.hpp"

namespace aquapool::protocol::samples {
namespace {

template <std::size_t N>
std::array<std::uint8_t, N> counting_bytes(std::uint8_t start) {
  std::array<std::uint8_t, N> bytes{};
  for (std::size_t i = 0; i < N; ++i) bytes[i] = static_cast<std::uint8_t>(start + i);
  return bytes;
}

Bytes some_bytes(std::size_t n, std::uint8_t seed) {
  Bytes bytes(n);
  for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<std::byte>(seed + 7 * i);
  return bytes;
}

PoolInfo pool_info(std::uint32_t id, const char* name, PoolKind kind) {
  return {.pool_id = id,
          .name = name,
          .kind = kind,
          .element_size = 80,
          .element_count = 12,
          .version = 0x0102030405060708};
}

}  // namespace

std::vector<Envelope> all_messages() {
  return {
      {1, Challenge{counting_bytes<kNonceSize>(1), "aquapoold@table"}},
      {2, Handshake{"node-left", "renderer", counting_bytes<kNonceSize>(40), counting_bytes<kProofSize>(90)}},
      {3, Welcome{0xfedcba9876543210, counting_bytes<kProofSize>(200), 30000}},
      {4, Allocate{"scene", PoolKind::Data, 512, 64}},
      {5, Attach{"projectors"}},
      {6, pool_info(7, "projectors", PoolKind::Projector)},
      {7, ListPools{}},
      {8, PoolList{{pool_info(1, "pipes", PoolKind::Pipe), pool_info(2, "sensors", PoolKind::Sensor)}}},
      {9, Subscribe{3}},
      {10, Unsubscribe{4}},
      {11, WriteBatch{5, -123456789, {{0, 2, some_bytes(8, 1)}, {9, 1, some_bytes(4, 2)}}}},
      {12, WriteAck{5, 77, 1'700'000'000'000'000'000}},
      {13, Update{6, 78, 1'700'000'000'000'000'001, 1'700'000'000'020'000'000, 3, {{4, 3, some_bytes(12, 3)}}}},
      {14, Snapshot{pool_info(6, "scene", PoolKind::Data), 11, 22, some_bytes(96, 4)}},
      {15, ClockPing{-1}},
      {16, ClockPong{100, 200, 300, counting_bytes<16>(40)}},
      {17, BarrierArrive{"wall", 1000, 79, 4}},
      {0, BarrierRelease{"wall", 1000, 78, 1'700'000'000'033'000'000, 3}},
      {18, ErrorMessage{ErrorCode::IndexOutOfRange, "elements 10..13 are outside pool 'scene' of 12 elements"}},
      {19, Ack{}},
      {0xffffffff, Bye{}},
      {20, StatsRequest{}},
      {21, Stats{{{"aquapool_commits_total", 12}, {"aquapool_errors_total{code=\"timeout\"}", 3}}}},
      {22, Resume{6, 0x1234567890abcdef, 77}},
      {23, Resumed{ResumeMode::Changes, 0x1234567890abcdef, 77,
                   Update{6, 80, 1'700'000'000'000'000'002, 0, 3, {{4, 3, some_bytes(12, 5)}}}}},
  };
}

}  // namespace aquapool::protocol::samples
