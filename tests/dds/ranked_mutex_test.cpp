// The lock order of client/dds: a RankedMutex taken after one of its rank or a later
// one throws instead of locking, per thread, and a condition wait gives the rank back
// with the mutex and takes it again with it.
#include "client/dds/ranked_mutex.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace aquapool::client::dds {
namespace {

TEST(RankedMutexTest, OnlyAMutexTakenOutOfOrderThrowsAndItStaysUnlocked) {
  const struct {
    const char* what;
    LockRank held;
    LockRank taken;
    bool throws;
  } cases[] = {
      {"inner then outer", LockRank::PoolWrites, LockRank::TransportState, true},
      {"the same rank twice (two transports)", LockRank::TransportState, LockRank::TransportState, true},
      {"sync state then transport state", LockRank::SyncState, LockRank::TransportState, true},
      {"domains then anything", LockRank::Domains, LockRank::WriterRights, true},
      {"transport state then pool writes", LockRank::TransportState, LockRank::PoolWrites, false},
      {"pool writes then writers", LockRank::PoolWrites, LockRank::Writers, false},
      {"transport state then writer rights", LockRank::TransportState, LockRank::WriterRights, false},
  };
  for (const auto& c : cases) {
    RankedMutex held(c.held);
    RankedMutex taken(c.taken);
    std::lock_guard hold(held);
    try {
      std::lock_guard take(taken);
      EXPECT_FALSE(c.throws) << c.what << ": locked out of order";
    } catch (const std::logic_error& error) {
      EXPECT_TRUE(c.throws) << c.what << ": " << error.what();
      EXPECT_NE(std::string(error.what()).find("lock order"), std::string::npos) << error.what();
      // Not locked: another thread can take it.
      std::thread([&] { std::lock_guard other(taken); }).join();
    }
  }
}

TEST(RankedMutexTest, UnlockingAnOuterMutexFirstKeepsTheInnerOneHeld) {
  RankedMutex state(LockRank::TransportState);
  RankedMutex writes(LockRank::PoolWrites);
  RankedMutex writers(LockRank::Writers);
  std::unique_lock outer(state);
  std::unique_lock inner(writes);
  outer.unlock();
  EXPECT_THROW(outer.lock(), std::logic_error);  // PoolWrites is still held
  std::lock_guard innermost(writers);
  SUCCEED();
}

TEST(RankedMutexTest, RanksArePerThread) {
  RankedMutex state(LockRank::TransportState);
  RankedMutex writers(LockRank::Writers);
  std::lock_guard inner(writers);
  bool locked = false;
  std::thread([&] {
    std::lock_guard outer(state);
    locked = true;
  }).join();
  EXPECT_TRUE(locked);
}

TEST(RankedMutexTest, AConditionWaitGivesTheRankBackAndTakesItAgain) {
  RankedMutex state(LockRank::TransportState);
  RankedMutex another_state(LockRank::TransportState);
  std::condition_variable_any changed;
  bool ready = false;
  std::unique_lock lock(state);
  std::thread notifier([&] {
    std::lock_guard notify(state);  // gets in only while the wait below has given it up
    ready = true;
    changed.notify_all();
  });
  changed.wait(lock, [&] { return ready; });
  notifier.join();
  EXPECT_THROW(another_state.lock(), std::logic_error);  // the rank is held again
  lock.unlock();
  std::lock_guard now(another_state);
  SUCCEED();
}

}  // namespace
}  // namespace aquapool::client::dds
