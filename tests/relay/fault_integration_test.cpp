// The network faults through the relay against a real aquapoold: after each,
// every subscriber reaches the server's version of the moment the fault ended, no
// acknowledged write is lost, versions never go back and every replica converges.
// The recovery bound asserted here is a hang guard (FaultRunOptions::give_up);
// the measured recovery times come from `aquapool-bench faults`.

#include <gtest/gtest.h>

#include "bench/faults/fault_run.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool::bench::faults {
namespace {

TEST(FaultIntegrationTest, EveryStandardFaultRecoversWithoutLosingAnAcknowledgedWrite) {
  test::ServerProcess server;
  int run = 0;
  for (const auto& scenario : standard_fault_scenarios()) {
    SCOPED_TRACE(scenario.name);
    FaultRunOptions options;
    options.server_port = server.port();
    options.pool = "faults-" + std::to_string(run++);
    const auto result = run_fault_scenario(options, scenario);
    EXPECT_GE(result.max_recovery_ms(), 0) << "a subscriber never caught up";
    EXPECT_EQ(result.lost_acked_writes, 0u);
    EXPECT_EQ(result.versions_went_back, 0u);
    EXPECT_TRUE(result.converged);
    EXPECT_GT(result.acked_writes, 0u);
    EXPECT_GE(result.final_version, result.version_at_fault_end);
  }
}

TEST(FaultIntegrationTest, ACutMakesEveryClientReconnect) {
  test::ServerProcess server;
  FaultRunOptions options;
  options.server_port = server.port();
  const auto result = run_fault_scenario(options, {"cut", "0 cut\n"});
  EXPECT_EQ(result.relay.cuts, options.subscribers + 1);  // the subscribers and the writer
  EXPECT_EQ(result.reconnects, options.subscribers + 1);
  EXPECT_TRUE(result.converged);
}

}  // namespace
}  // namespace aquapool::bench::faults
