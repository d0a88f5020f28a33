#include "server/timeout_sweep.hpp"

#include <gtest/gtest.h>

namespace aquapool::server {
namespace {

using std::chrono::milliseconds;

// The sweep is at most a tenth of the shortest timeout late, never spins and never
// sleeps through a default timeout for long.
TEST(TimeoutSweepTest, ThePeriodIsATenthOfTheShortestTimeoutWithinBounds) {
  struct Case {
    const char* what;
    milliseconds handshake, idle, write, period;
  };
  const Case cases[] = {
      {"the defaults", milliseconds{5000}, milliseconds{30000}, milliseconds{10000}, milliseconds{100}},
      {"a short write timeout", milliseconds{5000}, milliseconds{30000}, milliseconds{200}, milliseconds{20}},
      {"a short handshake timeout", milliseconds{150}, milliseconds{30000}, milliseconds{10000}, milliseconds{15}},
      {"a short idle timeout", milliseconds{5000}, milliseconds{300}, milliseconds{10000}, milliseconds{30}},
      {"below the floor", milliseconds{5}, milliseconds{30000}, milliseconds{10000}, milliseconds{1}},
  };
  for (const auto& c : cases) {
    ServerOptions options;
    options.handshake_timeout = c.handshake;
    options.idle_timeout = c.idle;
    options.write_timeout = c.write;
    EXPECT_EQ(sweep_period(options), c.period) << c.what;
  }
}

}  // namespace
}  // namespace aquapool::server
