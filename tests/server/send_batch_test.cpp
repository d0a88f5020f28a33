// A commit's fan-out sends, with a ring (one system call) and without (one send()
// each), over real loopback TCP: every frame reaches its socket in order, a socket
// that cannot take it all is told how much it took, a reset peer is told its error,
// and more sends than the ring holds go in several calls. Each case sends to two
// sockets at least, as a lone send is a plain send() either way.

#include "server/send_batch.hpp"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

namespace aquapool::server {
namespace {

using SharedBytes = SendBatch::SharedBytes;

// One loopback TCP connection: `writer` is the server's end, `reader` the subscriber's.
struct Connection {
  int writer = -1, reader = -1;
  Connection() {
    const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    EXPECT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    EXPECT_EQ(::listen(listener, 1), 0);
    EXPECT_EQ(::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length), 0);
    reader = ::socket(AF_INET, SOCK_STREAM, 0);
    EXPECT_EQ(::connect(reader, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    writer = ::accept(listener, nullptr, nullptr);
    ::close(listener);
  }
  ~Connection() {
    if (writer >= 0) ::close(writer);
    if (reader >= 0) ::close(reader);
  }
  std::string read(std::size_t bytes) const {
    std::string got(bytes, '\0');
    std::size_t filled = 0;
    while (filled < bytes) {
      const auto n = ::recv(reader, got.data() + filled, bytes - filled, 0);
      if (n <= 0) break;
      filled += static_cast<std::size_t>(n);
    }
    got.resize(filled);
    return got;
  }
};

SharedBytes frame_of(const std::string& text) {
  auto bytes = std::make_shared<protocol::Bytes>(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) (*bytes)[i] = static_cast<std::byte>(text[i]);
  return bytes;
}

struct Told {
  std::size_t size, bytes;
  int error;
  int order;
};

class Recorder final : public SendBatch::Sender {
 public:
  explicit Recorder(std::vector<int>* order, int id) : order_(order), id_(id) {}
  void sent(SharedBytes frame, std::size_t bytes, int error) override {
    told.push_back({frame->size(), bytes, error, id_});
    order_->push_back(id_);
  }
  std::vector<Told> told;

 private:
  std::vector<int>* order_;
  int id_;
};

// With a ring and without; a machine that refuses io_uring skips the first.
class SendBatchTest : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    if (GetParam() && !SendBatch(4, true).batched()) {
      GTEST_SKIP() << "io_uring refused here: " << SendBatch(4, true).why_not_batched();
    }
  }
};

TEST_P(SendBatchTest, EveryFrameReachesItsSocketInOrderAndEachSenderIsToldInTurn) {
  SendBatch batch(4, GetParam());
  EXPECT_EQ(batch.batched(), GetParam()) << batch.why_not_batched();
  std::vector<Connection> connections(10);  // more than the ring holds: several calls
  std::vector<int> order;
  std::vector<Recorder> recorders;
  recorders.reserve(connections.size());
  for (int i = 0; i < 10; ++i) recorders.emplace_back(&order, i);
  for (int round = 0; round < 2; ++round) {
    for (std::size_t i = 0; i < connections.size(); ++i) {
      batch.add(connections[i].writer, frame_of("round " + std::to_string(round) + " to " + std::to_string(i) + ";"),
                recorders[i]);
    }
    batch.flush();
  }
  std::vector<int> expected;
  for (int round = 0; round < 2; ++round) {
    for (int i = 0; i < 10; ++i) expected.push_back(i);
  }
  EXPECT_EQ(order, expected);
  for (std::size_t i = 0; i < connections.size(); ++i) {
    const std::string want = "round 0 to " + std::to_string(i) + ";round 1 to " + std::to_string(i) + ";";
    EXPECT_EQ(connections[i].read(want.size()), want) << i;
    for (const auto& told : recorders[i].told) {
      EXPECT_EQ(told.bytes, told.size) << i;
      EXPECT_EQ(told.error, 0) << i;
    }
  }
}

TEST_P(SendBatchTest, ASocketThatCannotTakeTheWholeFrameIsToldHowMuchItTook) {
  SendBatch batch(4, GetParam());
  Connection full;
  const int small = 4096;
  ASSERT_EQ(::setsockopt(full.writer, SOL_SOCKET, SO_SNDBUF, &small, sizeof small), 0);
  ASSERT_EQ(::setsockopt(full.reader, SOL_SOCKET, SO_RCVBUF, &small, sizeof small), 0);
  std::vector<int> order;
  Recorder recorder(&order, 0);
  // Beside another subscriber's send, so that the two go in one call where there is a ring.
  Connection bystander;
  Recorder beside(&order, 1);
  const auto big = frame_of(std::string(8 << 20, 'x'));  // far more than both buffers
  batch.add(full.writer, big, recorder);
  batch.add(bystander.writer, frame_of("update"), beside);
  batch.flush();
  ASSERT_EQ(beside.told.size(), 1u);
  EXPECT_EQ(beside.told[0].bytes, 6u);
  ASSERT_EQ(recorder.told.size(), 1u);
  EXPECT_EQ(recorder.told[0].error, 0) << "a full socket is not an error";
  EXPECT_LT(recorder.told[0].bytes, big->size());
  // Sends go on until the buffers are full (loopback moves what it can to the reader's
  // side meanwhile): then a send takes nothing, and says so without waiting.
  for (int i = 0; i < 1000 && recorder.told.back().bytes > 0; ++i) {
    batch.add(full.writer, big, recorder);
    batch.add(bystander.writer, frame_of("update"), beside);
    batch.flush();
    EXPECT_EQ(recorder.told.back().error, 0);
  }
  EXPECT_EQ(recorder.told.back().bytes, 0u) << "the buffers never filled";
}

TEST_P(SendBatchTest, AResetPeerIsToldItsError) {
  SendBatch batch(4, GetParam());
  Connection reset;
  const linger abort_now{1, 0};  // close with a reset, not a FIN
  ASSERT_EQ(::setsockopt(reset.reader, SOL_SOCKET, SO_LINGER, &abort_now, sizeof abort_now), 0);
  ::close(reset.reader);
  reset.reader = -1;
  std::vector<int> order;
  Recorder recorder(&order, 0);
  Connection bystander;
  Recorder beside(&order, 1);
  // The reset arrives with the first send at the latest; the one after it fails. The
  // other subscriber's send in the same call is not hurt by it.
  for (int i = 0; i < 3 && (recorder.told.empty() || recorder.told.back().error == 0); ++i) {
    batch.add(reset.writer, frame_of("update"), recorder);
    batch.add(bystander.writer, frame_of("update"), beside);
    batch.flush();
  }
  for (const auto& told : beside.told) EXPECT_EQ(told.error, 0);
  ASSERT_FALSE(recorder.told.empty());
  const int error = recorder.told.back().error;
  EXPECT_TRUE(error == ECONNRESET || error == EPIPE) << std::strerror(error);
}

INSTANTIATE_TEST_SUITE_P(RingAndPlain, SendBatchTest, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& param) { return param.param ? "ring" : "plain"; });

}  // namespace
}  // namespace aquapool::server
