#pragma once
// A checkpoint: the state of a scene's stateful effects (the snow) at one tick, so a
// render node that starts late loads it and replays only the ticks since instead of
// every tick from 0 (docs/SNOW.md, "Checkpoints"). Bytes in, bytes out: no GL, no
// sockets; node/checkpoint_keeper.hpp moves them through a pool.
//
//   checkpoint := "AQCK" | u32 format | u32 body length | u32 crc32c(body) | body
//   body       := string scene | u64 parameters | u64 tick | u32 n | n × section
//   section    := string effect path | string type | u64 seed | blob state
//
// `parameters` hashes the scene's objects and effects (their JSON, keys sorted): a
// changed street or snow setting is another simulation. Bytes after the body are
// ignored, because a pool holds a checkpoint followed by zeros.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "render/error.hpp"
#include "render/scene.hpp"

namespace aquapool::render {

// A checkpoint that cannot be used: `field()` names what was wrong or what differed
// ("seed", "format", "effects[1].covers[0].depth[12]"); the message says both values.
class CheckpointError : public RenderError {
 public:
  CheckpointError(std::string field, const std::string& message)
      : RenderError(field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

// Bumped whenever the bytes of a checkpoint or of an effect's state change meaning.
inline constexpr std::uint32_t kCheckpointFormat = 1;

struct CheckpointSection {
  std::string path;  // "effects[1]"
  std::string type;  // "snowfall"
  std::uint64_t seed = 0;
  std::vector<std::byte> state;  // the effect's own encoding
};

struct Checkpoint {
  std::string scene;
  std::uint64_t parameters = 0;  // scene_parameters()
  std::uint64_t tick = 0;
  std::vector<CheckpointSection> sections;  // one per stateful effect, in scene order
};

std::vector<std::byte> encode_checkpoint(const Checkpoint& checkpoint);

// Checks the frame (magic, format, length, checksum) and decodes the body. Throws
// CheckpointError: field "empty" for all-zero bytes (a pool nobody wrote yet),
// "magic", "format", "length", "checksum" or the body field that does not decode.
Checkpoint decode_checkpoint(std::span<const std::byte> bytes);

// Throws CheckpointError naming the first thing in which `found` is not a checkpoint
// of the simulation `expected` describes — "scene", "effects", "<path>.seed",
// "parameters" — with both values. Ticks and states are not compared.
void check_same_simulation(const Checkpoint& found, const Checkpoint& expected);

// FNV-1a 64 over the scene's objects and effects (type and JSON parameters).
std::uint64_t scene_parameters(const Scene& scene);

}  // namespace aquapool::render
