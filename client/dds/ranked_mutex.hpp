#pragma once
// The lock order of client/dds, as code rather than a comment: every mutex there is a
// RankedMutex, and a thread may lock one only while each RankedMutex it already holds
// has a lower rank. Two threads can then never wait on each other in a cycle; a lock
// taken out of order throws std::logic_error at once, on the first run that takes it,
// instead of deadlocking on the rare run where another thread holds the other lock.
//
// The order, outer first (LockRank):
//   TransportState  a DdsTransport's participant: its subscriptions, the pools it knows,
//                   connect and close
//   PoolWrites      its pools as a writer, one commit at a time (taken under
//                   TransportState by remember(), alone by write())
//   Writers         its table of DDS writers, one per topic
//   SyncState       SyncChannels' barrier groups and clock candidates, never held while
//                   it calls back into the transport
//   WriterRights    the writers learnt from DCPSPublication, asked under either of the
//                   two states above
//   Domains         the process's Cyclone domains (client/dds/dds_entity.cpp), released
//                   when a participant is deleted, under whatever its deleter holds
//
// Meets BasicLockable, so std::lock_guard, std::unique_lock and
// std::condition_variable_any work with it; waiting on a condition releases the rank
// with the mutex. The held ranks are per thread.

#include <cstdint>
#include <mutex>

namespace aquapool::client::dds {

enum class LockRank : std::uint8_t { TransportState, PoolWrites, Writers, SyncState, WriterRights, Domains };

class RankedMutex {
 public:
  explicit RankedMutex(LockRank rank) noexcept : rank_(rank) {}
  RankedMutex(const RankedMutex&) = delete;
  RankedMutex& operator=(const RankedMutex&) = delete;

  // Throws std::logic_error, without locking, when this thread holds a RankedMutex of
  // this rank or a later one.
  void lock();
  void unlock() noexcept;

 private:
  std::mutex mutex_;
  const LockRank rank_;
};

}  // namespace aquapool::client::dds
