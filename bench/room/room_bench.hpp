#pragma once
// `aquapool-bench room --hosts 3` (docs/BENCH.md, "Room lifecycle"): a room run the way
// a lab runs it, through an aquapool-agent on every host. The hosts are network
// namespaces on one bridge (bench/harness/bridged_hosts.hpp); the operator's side —
// what `aquapool-ctl room` does (room/room_control.hpp) — runs in the first one, as on
// the control machine. It brings a five-display room up (time until every display
// draws), SIGKILLs one node at a time (time until the agent's restart draws again),
// SIGKILLs a host's agent and starts it again (time until its displays draw again:
// it restarts what it ran), brings the room down and counts what is left running in
// every namespace. Writes room.csv.

#include <cstdint>
#include <filesystem>
#include <string>

#include "bench/harness/command.hpp"

namespace aquapool::bench::room {

struct RoomBenchOptions {
  std::uint32_t hosts = 3;
  std::uint32_t displays = 5;
  std::uint32_t kills = 5;  // node kills, a different display each time
  std::filesystem::path scene;
  std::string sync = "locked";
  std::filesystem::path out_dir = "out/room";
};

// ctest's SKIP_RETURN_CODE: this process may not create namespaces (no root, no `ip`).
inline constexpr int kRoomBenchSkipped = 77;

// 0 when every step did what it should (up, every restart drew again, nothing left
// after down); 1 otherwise, saying what failed.
int run_room_bench(const RoomBenchOptions& options);

harness::Command add_room_command(CLI::App& app);

}  // namespace aquapool::bench::room
