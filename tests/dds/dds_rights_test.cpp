// Rights over DDS, between real processes: a writer whose token is wrong is never
// applied and is named in a warning; local refusals carry the TCP transport's codes.
#include <algorithm>
#include <chrono>
#include <cstring>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include "client/client.hpp"
#include "pools/elements.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/process.hpp"

namespace aquapool::client {
namespace {

using namespace std::chrono_literals;

using test::eventually;

ClientOptions options_as(const std::string& role, const std::string& token) {
  auto options = test::dds_client_options(role, "rights-test-" + role);
  options.token = token;
  return options;
}

// The warnings this process logs while it lives.
class CapturedWarnings {
 public:
  CapturedWarnings() : sink_(std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(256)) {
    spdlog::default_logger()->sinks().push_back(sink_);
  }
  ~CapturedWarnings() {
    auto& sinks = spdlog::default_logger()->sinks();
    sinks.erase(std::remove(sinks.begin(), sinks.end(), sink_), sinks.end());
  }
  CapturedWarnings(const CapturedWarnings&) = delete;
  CapturedWarnings& operator=(const CapturedWarnings&) = delete;

  bool any_containing(const std::string& a, const std::string& b) const {
    const auto lines = sink_->last_formatted();
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& line) {
      return line.find(a) != std::string::npos && line.find(b) != std::string::npos;
    });
  }

 private:
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink_;
};

TEST(DdsRightsIntegrationTest, AWriterWithTheWrongTokenIsNeverAppliedAndIsNamed) {
  const std::string pool = "dds-rights." + std::to_string(getpid());
  CapturedWarnings warnings;
  Client writer(options_as("writer", "the-token"));
  const auto handle = writer.allocate(pool, protocol::PoolKind::Data, 4, 16);
  Client subscriber(options_as("node", "the-token"));
  const auto subscribed = subscriber.attach(pool);
  std::mutex seen_mutex;
  std::set<float> seen;
  subscriber.subscribe(subscribed, [&](const pools::Pool& state, const protocol::Update&) {
    std::vector<float> floats(state.data().size() / sizeof(float));
    std::memcpy(floats.data(), state.data().data(), state.data().size());
    std::lock_guard lock(seen_mutex);
    seen.insert(floats.begin(), floats.end());
  });

  // Same pool, same shape, role writer — but a token it guessed. Its commits carry
  // the values 1..5.
  test::Process forger({.argv = {AQUAPOOL_DDS_PEER, "--pool", pool, "--domain", std::to_string(test::test_dds_domain()),
                                 "--elements", "4", "--floats", "4", "--commits", "5", "--go-now", "--token",
                                 "a-guess", "--name", "forger"},
                        .split_stderr = true,
                        .stdin_pipe = true});
  ASSERT_EQ(forger.next_line(), "allocated");
  ASSERT_EQ(forger.next_line(), "wrote 5");
  // A hang guard only: discovery of the new process now and then takes longer than the
  // first burst, and Cyclone's next participant announcement is 30 s later.
  // The warning is all there is to see: over DDS there are no server counters.
  ASSERT_TRUE(eventually("a warning naming 'forger'",
                         [&] { return warnings.any_containing("'forger'", "does not match"); }, {.time = 45s}))
      << "no warning named the unauthorised writer";

  // The authorised writer's commit still goes through, and is all the subscriber saw.
  writer.write(handle, {{0, 4, pools::encode_floats(std::vector<float>(16, 1000.0f))}});
  auto reader = subscriber.reader(subscribed);
  ASSERT_TRUE(eventually("the subscriber holds the authorised commit", [&] { return reader.acquire().version() == 1; }));
  std::lock_guard lock(seen_mutex);
  EXPECT_EQ(seen, (std::set<float>{0.0f, 1000.0f})) << "the subscriber applied a forged commit";
}

TEST(DdsRightsIntegrationTest, LocalRefusalsCarryTheCodesOfTheTcpTransport) {
  const std::string pool = "dds-rights-local." + std::to_string(getpid());
  try {
    Client pilot(options_as("pilot", ""));
    FAIL() << "an unknown role connected";
  } catch (const protocol::ProtocolError& error) {
    EXPECT_EQ(error.code(), protocol::ErrorCode::AuthFailed);
    EXPECT_NE(std::string(error.what()).find("pilot"), std::string::npos) << error.what();
  }
  Client node(options_as("node", ""));
  try {
    node.allocate(pool, protocol::PoolKind::Data, 2, 4);
    FAIL() << "a node allocated";
  } catch (const protocol::ProtocolError& error) {
    EXPECT_EQ(error.code(), protocol::ErrorCode::PermissionDenied);
  }
  Client writer(options_as("writer", ""));
  writer.allocate(pool, protocol::PoolKind::Data, 2, 4);
  const auto handle = node.attach(pool);
  try {
    node.write_element(handle, 0, pools::encode_floats(std::vector<float>{1.0f}));
    FAIL() << "a node wrote";
  } catch (const protocol::ProtocolError& error) {
    EXPECT_EQ(error.code(), protocol::ErrorCode::PermissionDenied);
    EXPECT_NE(std::string(error.what()).find(pool), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace aquapool::client
