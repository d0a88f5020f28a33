#include "relay/relay.hpp"

#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>
#include <future>
#include <list>
#include <random>
#include <spdlog/spdlog.h>
#include <thread>

#include "relay/relay_link.hpp"

namespace aquapool::relay {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

namespace {

// Both sockets of one relayed connection and its two directions.
class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(tcp::socket client, LinkEnvironment to_target, LinkEnvironment to_client, std::uint64_t& open)
      : client_(std::move(client)),
        target_(client_.get_executor()),
        up_(client_, target_, to_target, [this] { close(false); }, [this] { pump(); }),
        down_(target_, client_, to_client, [this] { close(false); }, [this] { pump(); }),
        open_(open) {
    ++open_;
  }
  ~Connection() { --open_; }

  void start(const tcp::endpoint& target) {
    target_.async_connect(target, [self = shared_from_this()](const boost::system::error_code& ec) {
      if (ec) {
        spdlog::warn("relay: cannot reach the target: {}", ec.message());
        return self->close(false);
      }
      boost::system::error_code ignored;
      self->target_.set_option(tcp::no_delay(true), ignored);
      self->client_.set_option(tcp::no_delay(true), ignored);
      self->connected_ = true;
      self->pump();
    });
  }

  void pump() {
    if (closed_ || !connected_) return;
    const std::shared_ptr<void> keep_alive = shared_from_this();
    up_.pump(keep_alive);
    down_.pump(keep_alive);
    if (up_.finished() && down_.finished()) close(false);
  }

  // reset: abort with RST (a cut), else an orderly close.
  void close(bool reset) {
    if (closed_) return;
    closed_ = true;
    up_.stop();
    down_.stop();
    boost::system::error_code ignored;
    for (auto* socket : {&client_, &target_}) {
      if (reset) socket->set_option(asio::socket_base::linger(true, 0), ignored);
      socket->close(ignored);
    }
  }
  bool closed() const { return closed_; }

 private:
  tcp::socket client_;
  tcp::socket target_;
  RelayLink up_;
  RelayLink down_;
  std::uint64_t& open_;
  bool connected_ = false;
  bool closed_ = false;
};

}  // namespace

class Relay::Impl {
 public:
  explicit Impl(RelayOptions options)
      : options_(std::move(options)), acceptor_(io_), script_timer_(io_), random_(options_.seed) {
    try {
      const tcp::endpoint endpoint(asio::ip::make_address(options_.listen_address), options_.listen_port);
      acceptor_.open(endpoint.protocol());
      acceptor_.set_option(tcp::acceptor::reuse_address(true));
      acceptor_.bind(endpoint);
      acceptor_.listen();
      tcp::resolver resolver(io_);
      target_ = resolver.resolve(options_.target_host, std::to_string(options_.target_port)).begin()->endpoint();
    } catch (const boost::system::system_error& e) {
      throw std::runtime_error("relay cannot listen on " + options_.listen_address + ":" +
                               std::to_string(options_.listen_port) + " for " + options_.target_host + ":" +
                               std::to_string(options_.target_port) + ": " + e.code().message());
    }
    port_ = acceptor_.local_endpoint().port();
    accept();
    thread_ = std::thread([this] { io_.run(); });
  }

  ~Impl() {
    asio::post(io_, [this] {
      boost::system::error_code ignored;
      acceptor_.close(ignored);
      script_timer_.cancel();
        for (auto& c : connections_) c->close(false);
      connections_.clear();
    });
    // Every socket and timer is closed now, so run() returns once their handlers ran.
    thread_.join();
  }

  std::uint16_t port() const { return port_; }

  // Runs `f` on the I/O thread and waits for it: the relay's state has one owner.
  template <typename F>
  auto on_io(F f) {
    std::packaged_task<decltype(f())()> task(std::move(f));
    auto result = task.get_future();
    asio::post(io_, [&task] { task(); });
    return result.get();
  }

  void set_faults(const FaultState& state) {
    faults_ = state;
    // A link that waits for a blackhole to end, or holds a chunk, moves on now.
    for (auto& c : connections_) c->pump();
  }
  const FaultState& faults() const { return faults_; }

  void cut() {
    for (auto& c : connections_) {
      if (c->closed()) continue;
      c->close(true);
      ++stats_.cuts;
    }
    connections_.clear();
  }

  void run_script(FaultScript script) {
    script_ = std::move(script);
    script_running_ = true;
    next_step_ = 0;
    script_start_ = std::chrono::steady_clock::now();
    schedule_step();
  }

  void stop_script() {
    script_running_ = false;
    script_timer_.cancel();
  }
  bool script_running() const { return script_running_; }
  RelayStats stats() const { return stats_; }

 private:
  void accept() {
    acceptor_.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
      if (ec == asio::error::operation_aborted) return;
      if (!ec) on_accept(std::move(socket));
      accept();
    });
  }

  void on_accept(tcp::socket socket) {
    std::erase_if(connections_, [](const auto& c) { return c->closed(); });
    if (stats_.open >= options_.max_connections) {
      spdlog::warn("relay: {} connections open; closing a new one", stats_.open);
      return;
    }
    ++stats_.connections;
    auto connection = std::make_shared<Connection>(
        std::move(socket),
        LinkEnvironment{faults_, random_, options_.max_held_bytes, stats_.bytes_to_target, stats_.chunks_lost},
        LinkEnvironment{faults_, random_, options_.max_held_bytes, stats_.bytes_to_client, stats_.chunks_lost},
        stats_.open);
    connections_.push_back(connection);
    connection->start(target_);
  }

  void schedule_step() {
    if (!script_running_) return;
    if (next_step_ == script_.steps.size()) {
      if (!script_.loop) {
        script_running_ = false;
        return;
      }
      script_start_ += *script_.loop;
      next_step_ = 0;
    }
    script_timer_.expires_at(script_start_ + script_.steps[next_step_].at);
    script_timer_.async_wait([this](const boost::system::error_code& ec) {
      if (ec || !script_running_) return;
      const auto& step = script_.steps[next_step_++];
      ++stats_.script_steps;
      spdlog::info("relay: script at {} ms: {}", step.at.count(), step.describe());
      if (step.action == FaultStep::Action::Cut) {
        cut();
      } else {
        FaultState next = faults_;
        step.apply(next);
        set_faults(next);
      }
      schedule_step();
    });
  }

  RelayOptions options_;
  asio::io_context io_;
  tcp::acceptor acceptor_;
  asio::steady_timer script_timer_;
  tcp::endpoint target_;
  std::uint16_t port_ = 0;
  std::mt19937_64 random_;
  FaultState faults_;
  RelayStats stats_;
  // Held here too: a connection waiting out a blackhole has no operation pending.
  std::list<std::shared_ptr<Connection>> connections_;
  FaultScript script_;
  bool script_running_ = false;
  std::size_t next_step_ = 0;
  std::chrono::steady_clock::time_point script_start_;
  std::thread thread_;  // last: starts once everything above exists
};

Relay::Relay(RelayOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Relay::~Relay() = default;

std::uint16_t Relay::port() const { return impl_->port(); }
void Relay::set_faults(const FaultState& state) {
  impl_->on_io([&] { impl_->set_faults(state); });
}
FaultState Relay::faults() const {
  return impl_->on_io([&] { return impl_->faults(); });
}
void Relay::cut() {
  impl_->on_io([&] { impl_->cut(); });
}
void Relay::run_script(FaultScript script) {
  impl_->on_io([&] { impl_->run_script(std::move(script)); });
}
void Relay::stop_script() {
  impl_->on_io([&] { impl_->stop_script(); });
}
bool Relay::script_running() const {
  return impl_->on_io([&] { return impl_->script_running(); });
}
RelayStats Relay::stats() const {
  return impl_->on_io([&] { return impl_->stats(); });
}

}  // namespace aquapool::relay
