#include "console/node_status_feed.hpp"

#include <chrono>
#include <spdlog/spdlog.h>

namespace aquapool::console {

NodeStatusFeed::NodeStatusFeed(client::ClientOptions options)
    : options_(std::move(options)), thread_([this] { loop(); }) {}

NodeStatusFeed::~NodeStatusFeed() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::optional<node::NodeStatus> NodeStatusFeed::status(std::uint32_t slot) const {
  const std::lock_guard lock(mutex_);
  return slot < statuses_.size() ? statuses_[slot] : std::nullopt;
}

void NodeStatusFeed::loop() {
  std::string last_problem;
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    std::unique_ptr<client::Client> client;
    try {
      client = std::make_unique<client::Client>(options_);
      const auto pool = client->attach(std::string(node::kNodeStatusPool));
      client->subscribe(pool, [this](const pools::Pool& state, const protocol::Update&) {
        std::vector<std::optional<node::NodeStatus>> statuses;
        for (std::uint32_t i = 0; i < state.info().element_count; ++i) {
          try {
            statuses.push_back(node::decode_node_status(state.element(i)));
          } catch (const std::exception&) {
            statuses.emplace_back();  // a malformed slot says nothing
          }
        }
        const std::lock_guard guard(mutex_);
        statuses_ = std::move(statuses);
      });
      spdlog::info("console: reading node statuses from {}:{}", options_.host, options_.port);
      last_problem.clear();
      lock.lock();
      wake_.wait(lock, [&] { return stopping_; });
      lock.unlock();
    } catch (const std::exception& e) {
      if (e.what() != last_problem) spdlog::warn("console: no node statuses yet ({}); retrying each second", e.what());
      last_problem = e.what();
    }
    client.reset();
    lock.lock();
    wake_.wait_for(lock, std::chrono::seconds(1), [&] { return stopping_; });
  }
}

}  // namespace aquapool::console
