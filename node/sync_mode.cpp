#include "node/sync_mode.hpp"

namespace aquapool::node {

std::optional<SyncMode> sync_mode_from_name(std::string_view name) {
  if (name == "free") return SyncMode::Free;
  if (name == "locked") return SyncMode::Locked;
  if (name == "barrier") return SyncMode::Barrier;
  return std::nullopt;
}

std::string_view sync_mode_name(SyncMode mode) {
  switch (mode) {
    case SyncMode::Free: return "free";
    case SyncMode::Locked: return "locked";
    case SyncMode::Barrier: return "barrier";
  }
  return "unknown";
}

}  // namespace aquapool::node
