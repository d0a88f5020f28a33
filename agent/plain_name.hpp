#pragma once
// The names an agent takes for its processes and their files: each becomes a file
// name in the agent's folder, so only letters, digits, '.', '_' and '-', 1 to 64 of
// them, not starting with '.', which keeps every one of them inside that folder. A
// room's display names become node names on their agents and pass the same test
// (room/room_config.cpp). Header only: the room plan uses it without linking the agent.

#include <string_view>

namespace aquapool::agent {

inline bool is_plain_name(std::string_view name) {
  if (name.empty() || name.size() > 64 || name.front() == '.') return false;
  return name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") ==
         std::string_view::npos;
}

}  // namespace aquapool::agent
