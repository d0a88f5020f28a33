#include "node/node_status.hpp"

#include <gtest/gtest.h>

#include "protocol/error.hpp"

namespace aquapool::node {
namespace {

TEST(NodeStatusTest, RoundTripsEveryField) {
  NodeStatus s;
  s.written_at_ns = 1234567890123;
  s.frame_time_p95_ns = 31'000'000;
  s.drawn_version = 1ull << 40;
  s.frames = 99;
  s.missed_presents = 3;
  s.fps = 29.5f;
  s.sync = SyncMode::Barrier;
  s.grid_multiple = 3;
  s.stopped = true;
  s.update_lag_max_ns = 42'000'000;
  s.lag_multiple = 4;
  const auto bytes = encode_node_status(s);
  ASSERT_EQ(bytes.size(), kNodeStatusElementSize);
  EXPECT_EQ(decode_node_status(bytes), s);
}

TEST(NodeStatusTest, AnUnwrittenSlotIsNoStatus) {
  const protocol::Bytes zero(kNodeStatusElementSize);
  EXPECT_EQ(decode_node_status(zero), std::nullopt);
}

TEST(NodeStatusTest, MalformedElementsNameTheField) {
  NodeStatus good;
  good.written_at_ns = 1;
  const auto valid = encode_node_status(good);
  struct Case {
    const char* name;
    std::size_t offset;  // byte to change; SIZE_MAX: cut the element short
    std::uint8_t value;
    const char* message;
  };
  const Case cases[] = {
      {"short", SIZE_MAX, 0, "a node-status element is 64 bytes, got 63"},
      {"sync", 44, 7, "node-status sync: 7 is no sync mode"},
      {"stopped", 45, 2, "node-status stopped: expected 0 or 1"},
      {"grid_multiple", 46, 0, "node-status grid_multiple: 0"},
      {"lag_multiple", 58, 0, "node-status lag_multiple: 0"},
  };
  for (const auto& c : cases) {
    auto bytes = valid;
    if (c.offset == SIZE_MAX) {
      bytes.pop_back();
    } else {
      bytes[c.offset] = std::byte{c.value};
    }
    try {
      decode_node_status(bytes);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const protocol::ProtocolError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.name << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace aquapool::node
