#pragma once
// Roles and what each may do to which pools. A pattern is an exact pool name, a prefix
// ending in `*` ("sensors.*" matches "sensors.head"), or `*` alone (every pool).
// Here rather than in server/ because the DDS transport (client/dds/) enforces the
// same roles on the writers it hears, without a server.

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace aquapool::protocol {

// Where every render node publishes its frame times and state (node/node_status.hpp),
// and where locked nodes keep their common grid (node/locked_grid.hpp).
inline constexpr std::string_view kNodeStatusPool = "node-status";
inline constexpr std::string_view kNodeGridPool = "node-grid";
// Where one node of a room keeps the checkpoints of a stateful scene, for a node that
// restarts to load (node/checkpoint_keeper.hpp): "checkpoint.<scene name>".
inline constexpr std::string_view kCheckpointPools = "checkpoint.*";

bool pattern_matches(std::string_view pattern, std::string_view pool_name);

struct RoleRights {
  std::vector<std::string> read;
  std::vector<std::string> write;
  bool allocate = false;  // may create any pool

  bool can_read(std::string_view pool_name) const;
  bool can_write(std::string_view pool_name) const;
  // A role may create the pools it may write ("allocate" extends that to every pool):
  // a render node publishes its status into a pool nobody else allocates.
  bool can_allocate(std::string_view pool_name) const;
};

class AccessRights {
 public:
  // node: read everything, write (and so create) the node-status and node-grid
  // pools and the checkpoint pools; writer and admin: read, write and allocate everything.
  static AccessRights defaults();

  explicit AccessRights(std::map<std::string, RoleRights, std::less<>> roles);

  // nullptr for a role that does not exist.
  const RoleRights* find(std::string_view role) const;

 private:
  std::map<std::string, RoleRights, std::less<>> roles_;
};

}  // namespace aquapool::protocol
