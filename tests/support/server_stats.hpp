#pragma once
// One of aquapoold's counters by its Prometheus name, from a Stats reply or
// Client::stats(): what a test asserts on where the server counts what happened,
// rather than a sentence of its log. A counter that never moved is not listed, so
// a missing name reads as 0. Values travel as f64 (a time in seconds); the counters
// asserted on are whole numbers, exact below 2^53.

#include <cstdint>
#include <string_view>
#include <vector>

#include "protocol/messages.hpp"

namespace aquapool::test {

inline std::uint64_t stat_value(const std::vector<protocol::StatsEntry>& entries, std::string_view name) {
  for (const auto& entry : entries) {
    if (entry.name == name) return static_cast<std::uint64_t>(entry.value);
  }
  return 0;
}

}  // namespace aquapool::test
