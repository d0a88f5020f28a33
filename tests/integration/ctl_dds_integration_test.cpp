// aquapool-ctl over DDS (--transport dds): no server; the pool lives in this test
// process's writer, in a DDS domain of the test's own.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <thread>
#include <unistd.h>

#include "client/client.hpp"
#include "pools/elements.hpp"
#include "tests/support/run_command.hpp"

namespace aquapool::client {
namespace {

using namespace std::chrono_literals;

class CtlDdsIntegrationTest : public ::testing::Test {
 protected:
  const std::uint32_t domain = 1 + static_cast<std::uint32_t>(getpid()) % 200;
  const std::string pool = "ctl-dds-test.blocks." + std::to_string(getpid());

  ClientOptions writer_options() const {
    ClientOptions o;
    o.transport = "dds";
    o.dds_domain = domain;
    o.client_name = "ctl-dds-writer";
    o.role = "writer";  // allocates and writes; ctl itself reads as the default "node"
    o.request_timeout = 5s;
    return o;
  }

  test::RunResult ctl(const std::string& arguments) const {
    return test::run_command(std::string(AQUAPOOL_CTL_PATH) + " --transport dds --dds-domain " +
                             std::to_string(domain) + " " + arguments);
  }
};

TEST_F(CtlDdsIntegrationTest, ListAndDumpShowWhatAWriterInTheDomainPublished) {
  Client writer(writer_options());
  const auto blocks = writer.allocate(pool, protocol::PoolKind::Data, 3, 8);
  const float values[] = {1.5f, -2.0f};
  writer.write_element(blocks, 1, pools::encode_floats(values));

  const auto list = ctl("list");
  ASSERT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find(pool), std::string::npos) << list.output;

  const auto dump = ctl("dump " + pool);
  ASSERT_EQ(dump.exit_code, 0) << dump.output;
  const auto json = nlohmann::json::parse(dump.output.substr(dump.output.find('{')));
  EXPECT_EQ(json.at("version"), 1);
  EXPECT_EQ(json.at("elements").at(1), (nlohmann::json{1.5, -2.0})) << dump.output;
}

TEST_F(CtlDdsIntegrationTest, WatchPrintsUpdatesUntilTheCount) {
  Client writer(writer_options());
  const auto blocks = writer.allocate(pool, protocol::PoolKind::Data, 3, 8);
  std::atomic<bool> watching{true};
  std::thread feeder([&] {
    // Until the watcher has seen two updates; it may subscribe after any of these.
    for (float v = 1; watching.load() && v < 10000; ++v) {
      const float values[] = {v, v};
      writer.write_element(blocks, 0, pools::encode_floats(values));
      std::this_thread::sleep_for(20ms);
    }
  });
  const auto run = ctl("watch " + pool + " --count 2 --seconds 30");
  watching.store(false);
  feeder.join();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("\"snapshot\""), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("\"version\""), std::string::npos) << run.output;
}

TEST_F(CtlDdsIntegrationTest, WhatDdsCannotDoIsRefusedClearly) {
  const struct {
    std::string arguments, says;
  } cases[] = {
      {"--server 127.0.0.1:7400 list", "--transport dds reaches no server"},
      {"--dds-config /no/such.xml list", "--dds-config '/no/such.xml' is neither loopback, lan nor a readable file"},
      {"stats", "no server counters"},
      {"write some.pool 0 '[1, 2]'", "write over DDS: the pool's state lives in its writing process"},
  };
  for (const auto& c : cases) {
    const auto run = ctl(c.arguments);
    EXPECT_EQ(run.exit_code, 1) << c.arguments << ": " << run.output;
    EXPECT_NE(run.output.find(c.says), std::string::npos) << c.arguments << ": " << run.output;
  }
}

}  // namespace
}  // namespace aquapool::client
