#pragma once
// How big a pool may be. Every pool must fit one message both as a Snapshot and as
// the worst Update a DirtySet can build (every other element dirty, one range each),
// so the limits follow from the max message size.

#include <cstdint>
#include <optional>

#include "protocol/messages.hpp"

namespace aquapool::server {

// The effective element size (element_size 0: the kind's default), or an error
// naming the bad value.
std::uint32_t resolve_pool_shape(protocol::PoolKind kind, std::uint32_t element_size, std::uint32_t element_count,
                                 std::uint32_t max_message_size, std::optional<protocol::Error>& error);

}  // namespace aquapool::server
