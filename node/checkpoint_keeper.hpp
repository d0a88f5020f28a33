#pragma once
// Checkpoints of a node's stateful simulation (the snow) in a data pool on the server
// (docs/SNOW.md, "Checkpoints"). On start a node loads the checkpoint the pool holds,
// if it is of this simulation and not past the tick to draw, and replays only the
// ticks since; a node told to (--checkpoint-every N, one node of a room) writes one
// every N ticks. The frame loop only serialises the state (render::World::
// save_checkpoint); sending it to the server is this class's thread's business, so a
// slow server never stalls a frame. A scene without stateful effects touches no pool.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "client/client.hpp"
#include "render/world.hpp"

namespace aquapool::node {

struct CheckpointSettings {
  std::string pool;         // empty: checkpoints neither loaded nor written
  std::uint64_t every = 0;  // ticks between writes; 0: this node does not write
};

// Where a scene's checkpoints go unless the node is told otherwise. The prefix lets
// the default node role write them (protocol/access_rights.hpp).
std::string default_checkpoint_pool(const std::string& scene_name);

class CheckpointKeeper {
 public:
  CheckpointKeeper(client::Client& client, CheckpointSettings settings, const render::World& world);
  ~CheckpointKeeper();  // sends a checkpoint still waiting, then joins the thread
  CheckpointKeeper(const CheckpointKeeper&) = delete;
  CheckpointKeeper& operator=(const CheckpointKeeper&) = delete;

  // Loads the pool's checkpoint into `world` when it may: of this simulation and at
  // or before `tick`, the tick the node is about to draw. Returns the tick loaded;
  // nullopt when the node replays from 0, having logged why (no pool yet, nothing
  // written, refused with the field that differed, a tick that went back).
  std::optional<std::uint64_t> restore(render::World& world, std::uint64_t tick);
  // Call after each world.step(): serialises the world when its tick crossed a
  // multiple of `every` (and on the first call) and hands the bytes to the thread.
  void after_step(const render::World& world);

 private:
  client::Client& client_;
  const CheckpointSettings settings_;
  const bool stateful_;
  std::optional<std::uint64_t> last_saved_tick_;

  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<std::vector<std::byte>> pending_;  // the newest only: an older one is dropped
  std::uint64_t pending_tick_ = 0;
  bool stopping_ = false;
  double save_ms_max_ = 0;  // the longest serialisation on the frame loop, for the log
  std::optional<client::PoolHandle> handle_;  // the writer thread's
  std::thread writer_;

  void write_loop();
  void send(const std::vector<std::byte>& bytes, std::uint64_t tick);
};

}  // namespace aquapool::node
