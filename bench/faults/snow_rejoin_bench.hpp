#pragma once
// `aquapool-bench snow-rejoin`: how long a render node restarted late into the snow
// scene takes to draw the right frame, with and without a checkpoint (docs/SNOW.md,
// "Checkpoints"; target of issue 16: ≤ 2 s). aquapoold starts from a journal snapshot
// holding the scene's tick pool at the late tick (8 simulated hours by default), so no
// one has to commit that many versions. A first node, the room's checkpoint writer
// (--checkpoint-every), starts with no checkpoint and replays every tick from 0; once
// it has written its checkpoint the tick moves on to just before the writer's next
// one (every − 1 ticks at most: what a restarted node can have to replay), and a
// second node starts, loads the checkpoint,
// replays the rest and must draw the same pixels as the first. Also measured in this
// process: what serialising a checkpoint costs the writer's frame loop.

#include <cstdint>
#include <filesystem>

#include "bench/harness/command.hpp"

namespace aquapool::bench::faults {

struct SnowRejoinOptions {
  std::filesystem::path scene;
  std::uint64_t tick = 288'000;  // 8 simulated hours of scenes/snow.json (0.1 s a tick)
  std::uint64_t every = 1'800;   // the writer's --checkpoint-every: 3 simulated minutes, a minute at 30 Hz
  std::uint32_t width = 800, height = 600;
  std::filesystem::path out_dir = "out/snow-rejoin";
};

// Prints the tables, writes snow-rejoin.csv and snow-checkpoint-cost.csv; returns 0, or
// 1 when a node never drew the late tick or the two nodes' pixels differed.
int run_snow_rejoin_bench(const SnowRejoinOptions& options);

harness::Command add_snow_rejoin_command(CLI::App& app);

}  // namespace aquapool::bench::faults
