#include "room/node_status_watch.hpp"

#include <thread>

#include "client/server_address.hpp"

namespace aquapool::room {

namespace {

using Clock = std::chrono::steady_clock;

std::unique_ptr<client::Client> connect(const std::string& server, const std::string& token, Clock::time_point deadline) {
  for (;;) {
    try {
      auto options = client::options_for_server(server, "");
      options.token = token;
      options.client_name = "room-status";
      options.role = "node";  // reads every pool, writes none it touches here
      // Its clock pings are also what keeps aquapoold from closing an idle watcher.
      options.reconnect = false;
      return std::make_unique<client::Client>(options);
    } catch (const std::exception& e) {
      if (Clock::now() >= deadline) throw std::runtime_error("aquapoold at " + server + ": " + e.what());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace

NodeStatusWatch::NodeStatusWatch(const std::string& server, const std::string& token, Clock::time_point deadline)
    : latest_(node::kNodeStatusSlots), fresh_(node::kNodeStatusSlots), client_(connect(server, token, deadline)) {
  std::optional<client::PoolHandle> pool;
  while (!pool) {
    try {
      pool = client_->attach(std::string(node::kNodeStatusPool));
    } catch (const protocol::ProtocolError& e) {
      if (Clock::now() >= deadline) {
        throw std::runtime_error("aquapoold at " + server + ": no node-status pool yet (no node has started): " +
                                 e.what());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  client_->subscribe(*pool, [this](const pools::Pool& state, const protocol::Update& update) {
    // A snapshot (commits 0) is what the pool held before the watch: not fresh.
    const bool snapshot = update.commits == 0;
    std::lock_guard lock(mutex_);
    for (const auto& range : update.ranges) {
      for (std::uint32_t i = range.first; i < range.first + range.count && i < latest_.size(); ++i) {
        std::optional<node::NodeStatus> status;
        try {
          status = node::decode_node_status(state.element(i));
        } catch (const protocol::ProtocolError&) {
          continue;  // a malformed slot is not a node's status
        }
        latest_[i] = status;
        if (status && !snapshot) fresh_[i].push_back(*status);
      }
    }
    changed_.notify_all();
  });
}

NodeStatusWatch::~NodeStatusWatch() = default;

std::vector<std::optional<node::NodeStatus>> NodeStatusWatch::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

void NodeStatusWatch::forget(std::uint32_t slot) {
  std::lock_guard lock(mutex_);
  fresh_.at(slot).clear();
}

std::vector<std::uint32_t> NodeStatusWatch::wait_fresh(const std::vector<std::uint32_t>& slots, const Predicate& drawn,
                                                       Clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  std::vector<std::uint32_t> missing;
  const auto find_missing = [&] {
    missing.clear();
    for (const auto slot : slots) {
      bool found = false;
      for (const auto& status : fresh_.at(slot)) found = found || drawn(status);
      if (!found) missing.push_back(slot);
    }
    return missing.empty();
  };
  changed_.wait_until(lock, deadline, find_missing);
  find_missing();
  return missing;
}

}  // namespace aquapool::room
