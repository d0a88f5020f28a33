#include "relay/fault_script.hpp"

#include <gtest/gtest.h>

namespace aquapool::relay {
namespace {

using namespace std::chrono_literals;
using Action = FaultStep::Action;

TEST(FaultScriptTest, ParsesEveryCommandAndTheLoop) {
  const auto script = parse_fault_script(
      "# the soak mix\n"
      "0     delay 75 50\n"
      "1000  drop 0.5 300   # with its own RTO\n"
      "2000  blackhole on\n"
      "3000  blackhole off\n"
      "3000  throttle 100000\n"
      "4000  cut\n"
      "5000  clear\n"
      "loop  6000\n",
      "mix.txt");
  ASSERT_EQ(script.steps.size(), 7u);
  EXPECT_EQ(script.loop, 6000ms);
  FaultState state;
  for (const auto& step : script.steps) {
    if (step.at == 3000ms && step.action == Action::Throttle) break;
    step.apply(state);
  }
  EXPECT_EQ(state.delay, 75ms);
  EXPECT_EQ(state.jitter, 50ms);
  EXPECT_DOUBLE_EQ(state.drop_probability, 0.5);
  EXPECT_EQ(state.retransmit_timeout, 300ms);
  EXPECT_FALSE(state.blackhole);
  script.steps[4].apply(state);
  EXPECT_EQ(state.bandwidth_bytes_per_s, 100000u);
  EXPECT_EQ(script.steps[5].action, Action::Cut);
  script.steps[6].apply(state);
  EXPECT_EQ(state, FaultState{});
}

TEST(FaultScriptTest, BadScriptsAreRefusedNamingTheLineAndTheProblem) {
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"", "s.txt: the script has no steps"},
      {"# only a comment\n", "s.txt: the script has no steps"},
      {"0 dorp 0.5\n", "s.txt:1: 'dorp' is not a command (delay, drop, blackhole, throttle, cut, clear, or a loop line)"},
      {"0 drop 1\n", "s.txt:1: drop probability '1' is not a number in [0, 1)"},
      {"0 drop -0.1\n", "s.txt:1: drop probability '-0.1' is not a number in [0, 1)"},
      {"0 drop nan\n", "s.txt:1: drop probability 'nan' is not a number in [0, 1)"},
      {"0 drop 0.5 0\n", "s.txt:1: retransmission timeout must be at least 1 ms"},
      {"-5 cut\n", "s.txt:1: step time '-5' is not a whole number of milliseconds in 0..86400000"},
      {"1e3 cut\n", "s.txt:1: step time '1e3' is not a whole number of milliseconds in 0..86400000"},
      {"0 delay 10 20\n", "s.txt:1: jitter 20 ms exceeds the delay 10 ms"},
      {"0 delay\n", "s.txt:1: 'delay' takes 1–2 argument(s), got 0"},
      {"0 cut now\n", "s.txt:1: 'cut' takes 0 argument(s), got 1"},
      {"0 blackhole maybe\n", "s.txt:1: blackhole takes 'on' or 'off', not 'maybe'"},
      {"0 throttle 10\n", "s.txt:1: throttle '10' is not 0 (unlimited) or a whole number of bytes per second >= 1000"},
      {"2000 cut\n1000 cut\n", "s.txt:2: step time 1000 ms is earlier than the step before it"},
      {"2000 cut\nloop 1000\n", "s.txt:2: loop period 1000 ms is shorter than the last step's time"},
      {"0 cut\nloop 0\n", "s.txt:2: loop period must be at least 1 ms"},
      {"0 cut\nloop 10\n20 cut\n", "s.txt:3: nothing may follow the loop line"},
  };
  for (const auto& c : cases) {
    try {
      parse_fault_script(c.text, "s.txt");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const FaultScriptError& e) {
      EXPECT_EQ(std::string(e.what()), c.message) << c.text;
    }
  }
}

TEST(FaultScriptTest, AMissingFileIsNamed) {
  EXPECT_THROW(
      {
        try {
          load_fault_script("/nonexistent/faults.txt");
        } catch (const FaultScriptError& e) {
          EXPECT_STREQ(e.what(), "/nonexistent/faults.txt: cannot read the fault script");
          throw;
        }
      },
      FaultScriptError);
}

}  // namespace
}  // namespace aquapool::relay
