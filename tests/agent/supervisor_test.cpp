// The agent's restart bookkeeping on a virtual clock (agent/supervisor.hpp): no
// processes, no sleeping; times are values.
#include "agent/supervisor.hpp"

#include <gtest/gtest.h>

namespace aquapool::agent {
namespace {

using namespace std::chrono_literals;

const Clock::time_point t0{};

TEST(SupervisorTest, ANewProcessIsDueAtOnceAndRunsOnceStarted) {
  Supervisor s;
  s.add("node", {"aquapool-node"}, RestartPolicy::OnFailure);
  EXPECT_EQ(s.due(t0), std::vector<std::string>{"node"});
  s.started("node", 100, t0);
  EXPECT_EQ(s.find("node")->state, ProcessState::Running);
  EXPECT_TRUE(s.due(t0 + 1h).empty());
}

TEST(SupervisorTest, AFailedProcessWaitsItsBackoffThenIsDue) {
  Supervisor s;
  s.add("node", {"aquapool-node"}, RestartPolicy::OnFailure);
  s.started("node", 100, t0);
  s.exited(100, 1, t0 + 50ms);
  EXPECT_EQ(s.find("node")->state, ProcessState::Waiting);
  EXPECT_EQ(s.find("node")->last_exit, 1);
  EXPECT_TRUE(s.due(t0 + 299ms).empty());
  EXPECT_EQ(s.due(t0 + 300ms), std::vector<std::string>{"node"});
  EXPECT_EQ(s.next_due(), t0 + 300ms);
}

TEST(SupervisorTest, QuickExitsDoubleTheBackoffUpToItsCapAndReportFailing) {
  Supervisor s;
  s.add("crash", {"false"}, RestartPolicy::Always);
  auto now = t0;
  std::vector<std::chrono::milliseconds> waits;
  for (int i = 0; i < 8; ++i) {
    s.started("crash", 100 + i, now);
    s.exited(100 + i, 1, now);
    const auto* record = s.find("crash");
    waits.push_back(std::chrono::duration_cast<std::chrono::milliseconds>(record->restart_at - now));
    EXPECT_EQ(record->state, i + 1 >= 3 ? ProcessState::Failing : ProcessState::Waiting) << "exit " << i + 1;
    now = record->restart_at;
  }
  const std::vector<std::chrono::milliseconds> expected{250ms, 500ms, 1000ms, 2000ms, 4000ms, 8000ms, 8000ms, 8000ms};
  EXPECT_EQ(waits, expected);
}

TEST(SupervisorTest, AProcessThatExitsAtOnceIsNotRestartedInATightLoop) {
  Supervisor s;
  s.add("crash", {"false"}, RestartPolicy::Always);
  int starts = 0;
  std::int64_t pid = 1;
  for (auto now = t0; now < t0 + 60s; now += 10ms) {  // the agent's clock, ticking
    for (const auto& name : s.due(now)) {
      s.started(name, ++pid, now);
      ++starts;
      s.exited(pid, 1, now);
    }
  }
  // 0, 0.25, 0.75, 1.75, 3.75, 7.75, 15.75, then every 8 s: 13 starts in a minute.
  EXPECT_LE(starts, 13);
  EXPECT_GE(starts, 10);
}

TEST(SupervisorTest, ARunLongEnoughStartsTheBackoffOver) {
  Supervisor s;
  s.add("node", {"aquapool-node"}, RestartPolicy::OnFailure);
  auto now = t0;
  for (int i = 0; i < 4; ++i) {  // four quick failures: failing, 2 s back-off
    s.started("node", 10 + i, now);
    s.exited(10 + i, 1, now);
    now = s.find("node")->restart_at;
  }
  ASSERT_EQ(s.find("node")->state, ProcessState::Failing);
  s.started("node", 20, now);
  s.exited(20, 1, now + 10s);  // ran for the whole window
  EXPECT_EQ(s.find("node")->state, ProcessState::Waiting);
  EXPECT_EQ(s.find("node")->restart_at, now + 10s + 250ms);
  EXPECT_EQ(s.find("node")->starts, 5u);
}

TEST(SupervisorTest, PoliciesDecideWhetherAnExitIsRestarted) {
  const struct {
    RestartPolicy policy;
    int status;
    ProcessState after;
  } rows[] = {
      {RestartPolicy::OnFailure, 0, ProcessState::Exited},   {RestartPolicy::OnFailure, 3, ProcessState::Waiting},
      {RestartPolicy::OnFailure, -9, ProcessState::Waiting}, {RestartPolicy::Always, 0, ProcessState::Waiting},
      {RestartPolicy::Never, 1, ProcessState::Exited},       {RestartPolicy::Never, -9, ProcessState::Exited},
  };
  for (const auto& row : rows) {
    Supervisor s;
    s.add("p", {"x"}, row.policy);
    s.started("p", 7, t0);
    s.exited(7, row.status, t0 + 1s);
    EXPECT_EQ(s.find("p")->state, row.after) << restart_policy_name(row.policy) << " exit " << row.status;
  }
}

TEST(SupervisorTest, AStoppedProcessStaysStoppedWhenItExits) {
  Supervisor s;
  s.add("node", {"aquapool-node"}, RestartPolicy::Always);
  s.started("node", 42, t0);
  EXPECT_EQ(s.stop("node"), 42);
  s.exited(42, -15, t0 + 1s);
  EXPECT_EQ(s.find("node")->state, ProcessState::Stopped);
  EXPECT_TRUE(s.due(t0 + 1h).empty());
  EXPECT_FALSE(s.stop("node"));  // nothing to signal any more
}

TEST(SupervisorTest, AStoppedOrExitedProcessMayBeStartedAgainARunningOneNot) {
  Supervisor s;
  s.add("node", {"a"}, RestartPolicy::Never);
  s.started("node", 1, t0);
  EXPECT_THROW(s.add("node", {"b"}, RestartPolicy::Never), std::invalid_argument);
  s.exited(1, 0, t0 + 1s);
  s.add("node", {"b"}, RestartPolicy::Never);
  EXPECT_EQ(s.find("node")->argv, std::vector<std::string>{"b"});
  EXPECT_EQ(s.find("node")->state, ProcessState::Starting);
}

TEST(SupervisorTest, BadProcessesAreRefusedByName) {
  Supervisor s;
  EXPECT_THROW(s.add("", {"x"}, RestartPolicy::Always), std::invalid_argument);
  EXPECT_THROW(s.add("p", {}, RestartPolicy::Always), std::invalid_argument);
  EXPECT_THROW(s.add("p", {""}, RestartPolicy::Always), std::invalid_argument);
  EXPECT_THROW(s.stop("nobody"), std::invalid_argument);
  EXPECT_EQ(restart_policy_from_name("sometimes"), std::nullopt);
  EXPECT_EQ(restart_policy_from_name("on-failure"), RestartPolicy::OnFailure);
}

}  // namespace
}  // namespace aquapool::agent
