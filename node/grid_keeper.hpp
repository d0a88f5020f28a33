#pragma once
// Locked mode's side of the pools (locked_grid.hpp has the rules): follows the
// node-status pool and the node-grid plan, feeds the plan to the node's LockedGrid,
// and when this node leads, writes a new plan. The writes happen on the status
// publisher's thread (plan_if_leading()), never on the event thread or in a frame.

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "client/client.hpp"
#include "node/locked_grid.hpp"

namespace aquapool::node {

class GridKeeper {
 public:
  // Allocates node-grid if it is not there yet and subscribes to both pools; throws
  // protocol::ProtocolError when a pool cannot be had.
  GridKeeper(client::Client& client, std::shared_ptr<LockedGrid> grid, std::uint32_t self_slot);

  // Writes a new plan if this node leads and the live nodes need another grid.
  void plan_if_leading();

 private:
  struct Inputs {
    std::mutex mutex;
    std::vector<SlotStatus> statuses;
    std::optional<GridPlan> plan;
  };
  client::Client& client_;
  std::shared_ptr<LockedGrid> grid_;
  std::uint32_t self_;
  client::PoolHandle plan_pool_;
  // Shared with the update callbacks, which the Client may run until it is destroyed.
  std::shared_ptr<Inputs> inputs_ = std::make_shared<Inputs>();
};

}  // namespace aquapool::node
