// aquapool-ctl over DDS (--transport dds): no server; the pool lives in this test
// process's writer, in a DDS domain of the test's own.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include "client/client.hpp"
#include "pools/elements.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/process.hpp"

namespace aquapool::client {
namespace {

class CtlDdsIntegrationTest : public ::testing::Test {
 protected:
  const std::string pool = "ctl-dds-test.blocks." + std::to_string(getpid());

  // Allocates and writes; ctl itself reads as the default "node".
  static ClientOptions writer_options() { return test::dds_client_options("writer", "ctl-dds-writer"); }

  // aquapool-ctl over DDS in this process's domain, with what follows on its command line.
  static std::vector<std::string> ctl_argv(std::vector<std::string> arguments) {
    arguments.insert(arguments.begin(), {AQUAPOOL_CTL_PATH, "--transport", "dds", "--dds-domain",
                                         std::to_string(test::test_dds_domain())});
    return arguments;
  }
  static test::RunResult ctl(std::vector<std::string> arguments) { return test::run(ctl_argv(std::move(arguments))); }
};

TEST_F(CtlDdsIntegrationTest, ListAndDumpShowWhatAWriterInTheDomainPublished) {
  Client writer(writer_options());
  const auto blocks = writer.allocate(pool, protocol::PoolKind::Data, 3, 8);
  const float values[] = {1.5f, -2.0f};
  writer.write_element(blocks, 1, pools::encode_floats(values));

  const auto list = ctl({"list"});
  ASSERT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find(pool), std::string::npos) << list.output;

  const auto dump = ctl({"dump", pool});
  ASSERT_EQ(dump.exit_code, 0) << dump.output;
  const auto json = nlohmann::json::parse(dump.output.substr(dump.output.find('{')));
  EXPECT_EQ(json.at("version"), 1);
  EXPECT_EQ(json.at("elements").at(1), (nlohmann::json{1.5, -2.0})) << dump.output;
}

TEST_F(CtlDdsIntegrationTest, WatchPrintsUpdatesUntilTheCount) {
  Client writer(writer_options());
  const auto blocks = writer.allocate(pool, protocol::PoolKind::Data, 3, 8);
  test::Process watch({.argv = ctl_argv({"watch", pool, "--count", "2", "--seconds", "30"})});
  watch.wait_for_output("\"snapshot\"");
  // One commit at a time, each after the watcher printed the last. (The JSON's keys
  // are sorted: "version" comes last.)
  for (float v = 1; v <= 2; ++v) {
    const float values[] = {v, v};
    const auto version = writer.write_element(blocks, 0, pools::encode_floats(values)).version;
    watch.wait_for_output("\"version\":" + std::to_string(version) + "}");
  }
  EXPECT_EQ(watch.wait(), 0) << watch.output();
}

TEST_F(CtlDdsIntegrationTest, WhatDdsCannotDoIsRefusedClearly) {
  const struct {
    std::vector<std::string> arguments;
    std::string says;
  } cases[] = {
      {{"--server", "127.0.0.1:7400", "list"}, "--transport dds reaches no server"},
      {{"--dds-config", "/no/such.xml", "list"}, "--dds-config '/no/such.xml' is neither loopback, lan nor a readable file"},
      {{"stats"}, "no server counters"},
      {{"write", "some.pool", "0", "[1, 2]"}, "write over DDS: the pool's state lives in its writing process"},
  };
  for (const auto& c : cases) {
    const auto run = ctl(c.arguments);
    EXPECT_EQ(run.exit_code, 1) << c.arguments.front() << ": " << run.output;
    EXPECT_NE(run.output.find(c.says), std::string::npos) << c.arguments.front() << ": " << run.output;
  }
}

}  // namespace
}  // namespace aquapool::client
