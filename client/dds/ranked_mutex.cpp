#include "client/dds/ranked_mutex.hpp"

#include <stdexcept>
#include <string>

namespace aquapool::client::dds {

namespace {

// One bit per rank this thread holds. A set, not a stack: a std::unique_lock may
// unlock an outer mutex before an inner one.
thread_local std::uint32_t held_ranks = 0;

std::uint32_t bit(LockRank rank) { return std::uint32_t{1} << static_cast<unsigned>(rank); }

const char* rank_name(LockRank rank) {
  switch (rank) {
    case LockRank::TransportState: return "TransportState";
    case LockRank::PoolWrites: return "PoolWrites";
    case LockRank::Writers: return "Writers";
    case LockRank::SyncState: return "SyncState";
    case LockRank::WriterRights: return "WriterRights";
    case LockRank::Domains: return "Domains";
  }
  return "unknown";
}

}  // namespace

void RankedMutex::lock() {
  // The ranks at rank_ or later: holding any of them makes this lock out of order.
  const auto not_before = ~(bit(rank_) - 1);
  if (const auto conflicting = held_ranks & not_before; conflicting != 0) {
    auto held = LockRank::TransportState;
    while ((conflicting & bit(held)) == 0) held = static_cast<LockRank>(static_cast<unsigned>(held) + 1);
    throw std::logic_error(std::string("client/dds lock order: locking a ") + rank_name(rank_) +
                           " mutex while this thread holds a " + rank_name(held) +
                           " one (client/dds/ranked_mutex.hpp)");
  }
  mutex_.lock();
  held_ranks |= bit(rank_);
}

void RankedMutex::unlock() noexcept {
  held_ranks &= ~bit(rank_);
  mutex_.unlock();
}

}  // namespace aquapool::client::dds
