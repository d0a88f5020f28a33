#include "client/client.hpp"

#include <spdlog/spdlog.h>

namespace aquapool::client {

using protocol::ErrorCode;
using protocol::ProtocolError;

namespace {

std::int64_t local_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

protocol::Update snapshot_as_update(const pools::Pool& pool) {
  const protocol::ElementRange all{0, pool.element_count(), {}};
  return pools::make_update(pool, std::span(&all, 1), 0);
}

}  // namespace

Client::Client(ClientOptions options)
    : Client(options, make_transport(options.transport, options)) {}

Client::Client(ClientOptions options, std::unique_ptr<Transport> transport)
    : options_(std::move(options)), transport_(std::move(transport)), clock_(options_.clock_window, options_.clock_mode) {
  transport_->set_connection_handler([this](const ConnectionEvent& event) { on_connection(event); });
  transport_->connect();
  if (options_.clock_sync) {
    // The first burst runs here so that a new client already knows the server's clock.
    ping(options_.clock_burst);
    clock_thread_ = std::thread([this] { clock_loop(); });
  }
}

Client::~Client() {
  {
    std::lock_guard lock(clock_mutex_);
    stopping_ = true;
  }
  clock_cv_.notify_all();
  // Closed before the join: a clock ping in flight then ends at once instead of
  // holding the destructor for its whole request timeout (a reference that left
  // never answers). Closing also stops the handlers, which use the replicas below.
  transport_->close();
  if (clock_thread_.joinable()) clock_thread_.join();
  transport_.reset();
}

PoolHandle Client::allocate(const std::string& name, protocol::PoolKind kind, std::uint32_t count,
                            std::uint32_t element_size) {
  return PoolHandle(transport_->allocate({name, kind, count, element_size}));
}

PoolHandle Client::attach(const std::string& name) { return PoolHandle(transport_->attach(name)); }

std::vector<protocol::PoolInfo> Client::list_pools() { return transport_->list_pools(); }

std::vector<protocol::StatsEntry> Client::stats() { return transport_->stats(); }

void Client::subscribe(const PoolHandle& pool, UpdateCallback callback) {
  const auto name = pool.name();
  {
    std::lock_guard lock(replicas_mutex_);
    if (replicas_.contains(name)) {
      throw ProtocolError(ErrorCode::InvalidArgument, "already subscribed to pool '" + name + "'");
    }
  }
  auto shared_callback = std::make_shared<UpdateCallback>(std::move(callback));
  SubscriptionHandlers handlers;
  handlers.on_snapshot = [this, name, shared_callback](const protocol::Snapshot& snapshot, bool after_reconnect) {
    std::shared_ptr<Replica> replica;
    if (after_reconnect) {
      replica = replica_of(name);
      if (!replica) return;
      const auto before = replica->working().version();
      if (replica->apply_snapshot(snapshot)) {
        spdlog::warn("pool '{}': the server's epoch changed (version {} after reconnect, {} before); "
                     "taking its state as it is",
                     name, snapshot.pool.version, before);
      }
    } else {
      replica = std::make_shared<Replica>(snapshot);
      std::lock_guard lock(replicas_mutex_);
      replicas_[name] = replica;
    }
    if (*shared_callback) (*shared_callback)(replica->working(), snapshot_as_update(replica->working()));
  };
  handlers.on_update = [this, name, shared_callback](const protocol::Update& update) {
    const auto replica = replica_of(name);
    if (!replica || !replica->apply_update(update)) return;
    if (*shared_callback) (*shared_callback)(replica->working(), update);
  };
  transport_->subscribe(name, std::move(handlers));
}

void Client::unsubscribe(const PoolHandle& pool) {
  transport_->unsubscribe(pool.name());
  std::lock_guard lock(replicas_mutex_);
  replicas_.erase(pool.name());
}

ReplicaReader Client::reader(const PoolHandle& pool) {
  auto replica = replica_of(pool.name());
  if (!replica) throw ProtocolError(ErrorCode::InvalidArgument, "not subscribed to pool '" + pool.name() + "'");
  return ReplicaReader(std::move(replica));
}

protocol::WriteAck Client::write(const PoolHandle& pool, std::vector<protocol::ElementRange> ranges,
                                 std::int64_t present_at_ns) {
  return transport_->write(pool.name(), present_at_ns, std::move(ranges));
}

protocol::WriteAck Client::write_element(const PoolHandle& pool, std::uint32_t index,
                                         std::span<const std::byte> bytes, std::int64_t present_at_ns) {
  std::vector<protocol::ElementRange> ranges;
  ranges.push_back({index, 1, protocol::Bytes(bytes.begin(), bytes.end())});
  return write(pool, std::move(ranges), present_at_ns);
}

std::optional<protocol::BarrierRelease> Client::barrier(const std::string& group, std::uint64_t frame, std::uint64_t version, std::uint32_t expected,
                     std::chrono::milliseconds timeout) {
  return transport_->barrier({group, frame, version, expected}, timeout);
}

std::int64_t Client::server_now_ns() const { return local_now_ns() + clock_estimate().offset_ns; }

ClockEstimate Client::clock_estimate() const {
  std::lock_guard lock(clock_mutex_);
  return clock_.estimate();
}

void Client::on_connection(const ConnectionEvent& event) {
  if (event.state == ConnectionState::Connected && event.reconnected) {
    // Possibly another server process: its clock and the path to it are new.
    std::lock_guard lock(clock_mutex_);
    clock_.reset();
    clock_burst_due_ = true;
    clock_cv_.notify_all();
  }
  if (options_.on_connection) options_.on_connection(event);
}

void Client::ping(std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    try {
      const auto sample = transport_->clock_ping();
      std::lock_guard lock(clock_mutex_);
      clock_.add(sample);
    } catch (const ProtocolError& error) {
      // Disconnected: the reconnect will ask for a new burst.
      spdlog::debug("clock ping failed: {}", error.what());
      return;
    }
  }
}

void Client::clock_loop() {
  std::unique_lock lock(clock_mutex_);
  while (!stopping_) {
    const auto woken = [this] { return stopping_ || clock_burst_due_; };
    // A server on this process's clock needs no pings: the offset is exactly 0. The
    // thread then sleeps until a reconnect asks for a burst (the server may be another
    // one by then); the transport keeps the connection alive meanwhile.
    if (clock_.estimate().same_clock) clock_cv_.wait(lock, woken);
    else clock_cv_.wait_for(lock, options_.clock_interval, woken);
    if (stopping_) break;
    const auto count = clock_burst_due_ ? options_.clock_burst : std::size_t{1};
    clock_burst_due_ = false;
    lock.unlock();
    ping(count);
    lock.lock();
  }
}

std::shared_ptr<Replica> Client::replica_of(const std::string& pool) {
  std::lock_guard lock(replicas_mutex_);
  const auto it = replicas_.find(pool);
  return it == replicas_.end() ? nullptr : it->second;
}

}  // namespace aquapool::client
