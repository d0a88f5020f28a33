#include "node/grid_keeper.hpp"

#include <spdlog/spdlog.h>

#include "protocol/error.hpp"

namespace aquapool::node {

GridKeeper::GridKeeper(client::Client& client, std::shared_ptr<LockedGrid> grid, std::uint32_t self_slot)
    : client_(client),
      grid_(std::move(grid)),
      self_(self_slot),
      plan_pool_(client.allocate(std::string(kNodeGridPool), protocol::PoolKind::Data, 1, 64)) {
  client.subscribe(plan_pool_, [inputs = inputs_, grid = grid_](const pools::Pool& state, const protocol::Update&) {
    try {
      const auto plan = decode_grid_plan(state.element(0));
      if (!plan) return;
      grid->on_plan(*plan);
      std::lock_guard lock(inputs->mutex);
      inputs->plan = plan;
    } catch (const protocol::ProtocolError& e) {
      spdlog::warn("node: node-grid plan ignored: {}", e.what());
    }
  });
  // Allocated here too (the same shape attaches), as the publisher may not have yet.
  const auto status_pool = client.allocate(std::string(kNodeStatusPool), protocol::PoolKind::Data, kNodeStatusSlots,
                                           kNodeStatusElementSize);
  client.subscribe(status_pool, [inputs = inputs_](const pools::Pool& state, const protocol::Update&) {
    std::vector<SlotStatus> statuses;
    for (std::uint32_t i = 0; i < state.element_count(); ++i) {
      try {
        if (auto s = decode_node_status(state.element(i))) statuses.push_back({i, *s});
      } catch (const protocol::ProtocolError& e) {
        spdlog::warn("node: node-status slot {} ignored: {}", i, e.what());
      }
    }
    std::lock_guard lock(inputs->mutex);
    inputs->statuses = std::move(statuses);
  });
}

void GridKeeper::plan_if_leading() {
  std::optional<GridPlan> next;
  {
    std::lock_guard lock(inputs_->mutex);
    next = replan(grid_->rule(), inputs_->statuses, inputs_->plan, client_.server_now_ns(), self_);
  }
  if (!next) return;
  spdlog::info("node: grid from {} to {} display periods (D {} ms) at {}", next->now.multiple, next->next.multiple,
               decision_of(grid_->rule(), next->next).budget_ns / 1'000'000, next->switch_at_ns);
  client_.write_element(plan_pool_, 0, encode_grid_plan(*next));
}

}  // namespace aquapool::node
