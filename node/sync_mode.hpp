#pragma once
// How a node picks the state it draws for a frame (docs/SYNC.md):
//   free    — the newest state it holds, presented as soon as drawn (the paper's set-up);
//   locked  — frames on a grid of the server's clock; frame T draws the newest version
//             stamped ≤ T − D (D: the latency budget), and is presented at T;
//   barrier — the server releases each frame with the version every member holds and
//             a time at which all present it.

#include <optional>
#include <string_view>

namespace aquapool::node {

enum class SyncMode { Free, Locked, Barrier };

std::optional<SyncMode> sync_mode_from_name(std::string_view name);
std::string_view sync_mode_name(SyncMode mode);

}  // namespace aquapool::node
