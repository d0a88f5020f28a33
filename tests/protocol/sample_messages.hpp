#pragma once
// One envelope of every message type, with every field away from its default so a
// field the codec forgets to write or read shows up as a difference.

#include <vector>

#include "protocol/messages.hpp"

namespace aquapool::protocol::samples {

// In MessageType order: all_messages()[i] holds the alternative of index i.
std::vector<Envelope> all_messages();

}  // namespace aquapool::protocol::samples
