#include "protocol/access_rights.hpp"

#include <algorithm>

namespace aquapool::protocol {
namespace {

bool any_matches(const std::vector<std::string>& patterns, std::string_view pool_name) {
  return std::any_of(patterns.begin(), patterns.end(),
                     [&](const std::string& p) { return pattern_matches(p, pool_name); });
}

}  // namespace

bool pattern_matches(std::string_view pattern, std::string_view pool_name) {
  if (!pattern.empty() && pattern.back() == '*') {
    return pool_name.substr(0, pattern.size() - 1) == pattern.substr(0, pattern.size() - 1);
  }
  return pattern == pool_name;
}

bool RoleRights::can_read(std::string_view pool_name) const { return any_matches(read, pool_name); }
bool RoleRights::can_write(std::string_view pool_name) const { return any_matches(write, pool_name); }
bool RoleRights::can_allocate(std::string_view pool_name) const { return allocate || can_write(pool_name); }

AccessRights AccessRights::defaults() {
  const RoleRights everything{{"*"}, {"*"}, true};
  return AccessRights({{"node", RoleRights{{"*"}, {std::string(kNodeStatusPool), std::string(kNodeGridPool), std::string(kCheckpointPools)}, false}}, {"writer", everything}, {"admin", everything}});
}

AccessRights::AccessRights(std::map<std::string, RoleRights, std::less<>> roles) : roles_(std::move(roles)) {}

const RoleRights* AccessRights::find(std::string_view role) const {
  const auto it = roles_.find(role);
  return it == roles_.end() ? nullptr : &it->second;
}

}  // namespace aquapool::protocol
