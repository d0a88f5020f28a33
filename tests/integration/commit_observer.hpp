#pragma once
// What the client integration suites share: commits whose every float is one value
// (a state mixing two values is half of one commit) and a subscriber's record of
// the updates it saw, filled on the client's event thread.

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <limits>
#include <mutex>
#include <vector>

#include "client/client.hpp"
#include "pools/elements.hpp"
#include "tests/support/eventually.hpp"

namespace aquapool::client::test_support {

using aquapool::test::kHangGuard;
inline constexpr std::uint32_t kElements = 16;
inline constexpr std::uint32_t kFloats = 8;

inline std::vector<protocol::ElementRange> uniform_batch(float value) {
  return {{0, kElements, pools::encode_floats(std::vector<float>(std::size_t{kElements} * kFloats, value))}};
}

// The value of a state where every float must be equal; NaN when it is not.
inline float uniform_value(const pools::Pool& pool) {
  const auto data = pools::decode_floats(pool.data());
  for (const float f : data) {
    if (f != data.front()) return std::numeric_limits<float>::quiet_NaN();
  }
  return data.front();
}

struct Observed {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::uint64_t> versions;
  std::vector<std::uint32_t> commits;
  float last_value = 0;
  std::size_t torn = 0;
  std::size_t backwards = 0;

  UpdateCallback callback() {
    return [this](const pools::Pool& state, const protocol::Update& update) {
      std::lock_guard lock(mutex);
      if (!versions.empty() && update.version <= versions.back() && update.commits != 0) ++backwards;
      versions.push_back(update.version);
      commits.push_back(update.commits);
      last_value = uniform_value(state);
      if (std::isnan(last_value)) ++torn;
      for (const auto& range : update.ranges) {
        for (const float f : pools::decode_floats(range.bytes)) {
          if (f != last_value) ++torn;
        }
      }
      changed.notify_all();
    };
  }

  bool wait_for_version(std::uint64_t version) {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, kHangGuard, [&] { return !versions.empty() && versions.back() >= version; });
  }

  bool wait_for_value(float value) {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, kHangGuard, [&] { return !versions.empty() && last_value == value; });
  }
};

}  // namespace aquapool::client::test_support
