#pragma once
// The state of a snowfall and of the snow it landed, as the bytes of a checkpoint
// section (render/checkpoint.hpp): the flakes in the air, every cover's depths and
// limits, every kerb's joins. Decoding checks every value against the field it is
// for — shape, finiteness, 0 ≤ depth ≤ limit ≤ the cover's maximum — so applying it
// cannot fail halfway. No GL.
//
//   state := u64 tick | u64 landed | u64 missed | u32 n | n × (f32 x, y, z, phase)
//            | u32 covers | covers × (u32 columns | u32 rows | points × f32 depth | points × f32 limit)
//            | u32 kerbs | kerbs × (u32 points | points × u8 joined)

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "render/snow/flakes.hpp"
#include "render/snow/snow_field.hpp"

namespace aquapool::render::snow {

struct SnowState {
  FlakeState flakes;
  std::vector<CoverState> covers;
  std::vector<std::vector<bool>> joins;
};

// Straight from the flake system and the field, with no copy of the state between:
// this runs on a node's frame loop.
std::vector<std::byte> encode_snow_state(const FlakeSystem& flakes, const SnowField& field);
// Throws render::CheckpointError whose field starts with `path`
// ("effects[1].covers[2].depth[17]: -0.5 is below 0").
SnowState decode_snow_state(std::span<const std::byte> bytes, const SnowField& field, const std::string& path);
// Puts a decoded state into a flake system and the field it was decoded for.
void apply_snow_state(SnowState state, FlakeSystem& flakes, SnowField& field);

}  // namespace aquapool::render::snow
