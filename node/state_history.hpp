#pragma once
// The recent versions of one data pool, as the node's sync modes need them
// (pools/version_history.hpp).

#include <cstdint>
#include <memory>

#include "pools/version_history.hpp"
#include "render/effect.hpp"

namespace aquapool::node {

struct PoolVersion {
  std::uint64_t version = 0;
  std::int64_t commit_time_ns = 0;  // server clock
  std::int64_t present_at_ns = 0;   // server clock; the writer's stamp
  render::DataElements elements;
};

using PoolVersionPtr = std::shared_ptr<const PoolVersion>;
using StateHistory = pools::VersionHistory<PoolVersion>;

}  // namespace aquapool::node
