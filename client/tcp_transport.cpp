#include "client/tcp_transport.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <boost/asio.hpp>
#include <condition_variable>
#include <deque>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <thread>
#include <unordered_map>

#include "protocol/auth_proof.hpp"
#include "protocol/codec.hpp"
#include "protocol/steady_clock.hpp"

namespace aquapool::client {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using protocol::ErrorCode;
using protocol::ErrorMessage;
using protocol::Message;
using protocol::ProtocolError;

namespace {

protocol::Nonce random_nonce() {
  // A client nonce must not repeat, it need not be secret: random_device suffices.
  std::random_device device;
  protocol::Nonce nonce{};
  for (auto& byte : nonce) byte = static_cast<std::uint8_t>(device());
  return nonce;
}

std::string type_name(const Message& message) { return std::string(protocol::message_type_name(protocol::type_of(message))); }

// A resumed subscription's full snapshot in the form the handlers take.
protocol::Snapshot as_snapshot(protocol::PoolInfo info, const protocol::Update& update) {
  info.version = update.version;
  protocol::Snapshot snapshot{info, update.commit_time_ns, update.present_at_ns,
                              protocol::Bytes(std::size_t{info.element_count} * info.element_size)};
  for (const auto& range : update.ranges) {
    const auto offset = std::size_t{range.first} * info.element_size;
    if (offset + range.bytes.size() > snapshot.data.size()) continue;  // not this pool's shape
    std::copy(range.bytes.begin(), range.bytes.end(), snapshot.data.begin() + static_cast<std::ptrdiff_t>(offset));
  }
  return snapshot;
}

// One reply slot: set once, on the I/O thread, by the reply, a connection loss or
// the close; the caller waits on the future with its own timeout.
struct Waiter {
  std::promise<Message> promise;
  bool done = false;

  void finish(Message message) {
    if (done) return;
    done = true;
    promise.set_value(std::move(message));
  }
};

}  // namespace

class TcpTransport::Session {
 public:
  explicit Session(TransportOptions options)
      : options_(std::move(options)),
        work_(asio::make_work_guard(io_)),
        socket_(io_),
        resolver_(io_),
        phase_timer_(io_),
        backoff_timer_(io_),
        pool_retry_timer_(io_),
        backoff_(options_.backoff_initial),
        thread_([this] { run(); }) {}

  ~Session() {
    close();
    io_.stop();
    thread_.join();
  }

  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  void connect() {
    check_not_io_thread("connect");
    auto waiter = std::make_shared<Waiter>();
    auto future = waiter->promise.get_future();
    asio::post(io_, [this, waiter] {
      connect_waiter_ = waiter;
      start_attempt();
    });
    // The I/O thread bounds each phase itself; this is only a hang guard.
    if (future.wait_for(options_.connect_timeout + options_.request_timeout + std::chrono::seconds(1)) !=
        std::future_status::ready) {
      throw ProtocolError(ErrorCode::Timeout, "no answer while connecting to " + endpoint());
    }
    const auto outcome = future.get();
    if (const auto* error = std::get_if<ErrorMessage>(&outcome)) throw ProtocolError(error->code, error->message);
  }

  void close() {
    {
      std::lock_guard lock(state_mutex_);
      if (closed_) return;
      closed_ = true;
      ready_ = false;
    }
    state_cv_.notify_all();
    if (std::this_thread::get_id() == thread_.get_id()) return;
    auto waiter = std::make_shared<Waiter>();
    auto future = waiter->promise.get_future();
    asio::post(io_, [this, waiter] { shut_down(waiter); });
    // A peer that stops reading must not hold the close up: past this, the
    // destructor stops the I/O context anyway.
    future.wait_for(std::chrono::milliseconds(500));
  }

  bool connected() const {
    std::lock_guard lock(state_mutex_);
    return ready_;
  }

  void set_connection_handler(std::function<void(const ConnectionEvent&)> handler) {
    std::lock_guard lock(state_mutex_);
    connection_handler_ = std::move(handler);
  }

  // --- blocking requests (caller threads) ---

  template <typename Reply>
  Reply call(Message request, std::optional<std::string> pool = std::nullopt,
             std::function<void(const Message&)> on_reply = {}) {
    const auto what = type_name(request);
    auto reply = request_and_wait(std::move(request), std::move(pool), std::move(on_reply), options_.request_timeout);
    if (auto* typed = std::get_if<Reply>(&reply)) return std::move(*typed);
    throw ProtocolError(ErrorCode::UnexpectedMessage, "server answered " + what + " with " + type_name(reply));
  }

  void remember_pool(const protocol::PoolInfo& info, std::optional<protocol::Allocate> allocated) {
    // I/O thread: a pool is re-attached (or re-allocated) by name after a reconnect.
    auto& entry = pools_[info.name];
    entry.info = info;
    entry.attached = true;
    if (allocated) entry.allocated = std::move(allocated);
  }

  void subscribe(const std::string& pool, SubscriptionHandlers handlers) {
    auto shared = std::make_shared<Subscription>(Subscription{std::move(handlers), 0, 0});
    // A Resume with no history: the server answers with a full snapshot and its
    // history id, which the next Resume (after a reconnect) sends back.
    call<protocol::Resumed>(protocol::Resume{}, pool, [this, pool, shared](const Message& reply) {
      const auto* resumed = std::get_if<protocol::Resumed>(&reply);
      if (resumed == nullptr) return;
      auto& entry = pools_[pool];
      const auto snapshot = as_snapshot(entry.info, resumed->update);
      shared->history_id = resumed->history_id;
      shared->held_version = snapshot.pool.version;
      // Registered on the I/O thread before the next message is read, so no update
      // of this subscription can slip past the snapshot.
      entry.subscription = shared;
      subscribed_by_id_[entry.info.pool_id] = shared;
      run_handler("snapshot of '" + pool + "'", [&] { shared->handlers.on_snapshot(snapshot, false); });
    });
  }

  void unsubscribe(const std::string& pool) {
    call<protocol::Ack>(protocol::Unsubscribe{}, pool, [this, pool](const Message& reply) {
      if (!std::holds_alternative<protocol::Ack>(reply)) return;
      auto& entry = pools_[pool];
      entry.subscription.reset();
      subscribed_by_id_.erase(entry.info.pool_id);
    });
  }

  ClockSample clock_ping() {
    auto t4 = std::make_shared<std::int64_t>(0);
    const auto pong = call<protocol::ClockPong>(protocol::ClockPing{}, std::nullopt,
                                                [t4](const Message&) { *t4 = protocol::steady_now_ns(); });
    return {pong.t1, pong.t2, pong.t3, *t4};
  }

  std::optional<protocol::BarrierRelease> barrier(const protocol::BarrierArrive& arrive,
                                                  std::chrono::milliseconds timeout) {
    try {
      auto reply = request_and_wait(arrive, std::nullopt, {}, timeout, true);
      if (auto* release = std::get_if<protocol::BarrierRelease>(&reply)) return std::move(*release);
      throw ProtocolError(ErrorCode::UnexpectedMessage, "server answered BarrierArrive with " + type_name(reply));
    } catch (const ProtocolError& error) {
      if (error.code() == ErrorCode::Timeout && connected()) return std::nullopt;
      throw;
    }
  }

 private:
  enum class Phase { Idle, Connecting, AwaitChallenge, AwaitWelcome, Resyncing, Ready, Closed };

  // A subscription and where it can resume from after a reconnect.
  struct Subscription {
    SubscriptionHandlers handlers;
    std::uint64_t history_id = 0;  // the server run its versions belong to
    std::uint64_t held_version = 0;
  };

  struct PoolEntry {
    protocol::PoolInfo info;
    bool attached = false;
    std::optional<protocol::Allocate> allocated;
    std::shared_ptr<Subscription> subscription;
  };

  struct Pending {
    std::function<void(const Message&)> on_reply;
    std::shared_ptr<Waiter> waiter;  // null for the I/O thread's own requests
  };

  struct BarrierWaiter {
    std::string group;
    std::uint64_t frame = 0;
    std::shared_ptr<Waiter> waiter;
  };

  TransportOptions options_;
  asio::io_context io_;
  asio::executor_work_guard<asio::io_context::executor_type> work_;
  tcp::socket socket_;
  tcp::resolver resolver_;
  asio::steady_timer phase_timer_;
  asio::steady_timer backoff_timer_;
  asio::steady_timer pool_retry_timer_;

  // Shared with caller threads.
  mutable std::mutex state_mutex_;
  std::condition_variable state_cv_;
  bool ready_ = false;
  bool closed_ = false;
  bool gave_up_ = false;  // dropped with reconnect off
  std::string last_error_ = "not connected yet";
  std::function<void(const ConnectionEvent&)> connection_handler_;
  std::atomic<std::uint32_t> next_request_id_{1};

  // I/O thread only. A connection attempt's callbacks carry its generation and do
  // nothing once it changed, which is how a dropped socket's handlers are retired.
  Phase phase_ = Phase::Idle;
  std::uint64_t generation_ = 0;
  bool ever_connected_ = false;
  std::chrono::milliseconds backoff_;
  std::shared_ptr<Waiter> connect_waiter_;
  protocol::Nonce client_nonce_{};
  protocol::Nonce server_nonce_{};
  std::vector<std::byte> read_buffer_;
  std::size_t read_filled_ = 0;
  std::deque<std::vector<std::byte>> write_queue_;
  bool writing_ = false;
  std::shared_ptr<Waiter> close_waiter_;
  std::unordered_map<std::uint32_t, Pending> pending_;
  std::unordered_map<std::uint32_t, BarrierWaiter> barrier_waiters_;
  std::map<std::string, PoolEntry> pools_;
  std::unordered_map<std::uint32_t, std::shared_ptr<Subscription>> subscribed_by_id_;
  std::size_t resync_outstanding_ = 0;
  std::chrono::milliseconds pool_retry_delay_{0};

  std::thread thread_;  // last: starts once everything above exists

  void run() {
    try {
      io_.run();
    } catch (const std::exception& e) {
      spdlog::critical("aquapool client I/O thread stopped: {}", e.what());
    }
  }

  std::string endpoint() const { return options_.host + ":" + std::to_string(options_.port); }

  void check_not_io_thread(std::string_view what) const {
    if (std::this_thread::get_id() == thread_.get_id()) {
      throw std::logic_error(std::string(what) +
                             " called from a transport handler; handlers run on the I/O thread and must not block");
    }
  }

  void wait_ready(std::chrono::steady_clock::time_point deadline, std::string_view what) {
    std::unique_lock lock(state_mutex_);
    if (!state_cv_.wait_until(lock, deadline, [&] { return ready_ || closed_ || gave_up_; })) {
      throw ProtocolError(ErrorCode::Timeout, std::string(what) + " failed: not connected to " + endpoint() +
                                                  " within " + std::to_string(options_.request_timeout.count()) +
                                                  " ms (" + last_error_ + ")");
    }
    if (closed_) throw ProtocolError(ErrorCode::ShuttingDown, std::string(what) + " failed: the client is closed");
    if (!ready_) {
      throw ProtocolError(ErrorCode::Timeout,
                          std::string(what) + " failed: disconnected from " + endpoint() + " (" + last_error_ + ")");
    }
  }

  // Sends `request` once connected and waits for its reply. `pool` names the pool
  // whose current id is filled in on the I/O thread (ids change across reconnects).
  Message request_and_wait(Message request, std::optional<std::string> pool,
                           std::function<void(const Message&)> on_reply, std::chrono::milliseconds timeout,
                           bool is_barrier = false) {
    const auto what = type_name(request);
    check_not_io_thread(what);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    wait_ready(std::chrono::steady_clock::now() + options_.request_timeout, what);
    auto id = next_request_id_.fetch_add(1);
    if (id == 0) id = next_request_id_.fetch_add(1);  // 0 marks pushes
    auto waiter = std::make_shared<Waiter>();
    auto future = waiter->promise.get_future();
    asio::post(io_, [this, id, waiter, is_barrier, request = std::move(request), pool = std::move(pool),
                     on_reply = std::move(on_reply)]() mutable {
      if (phase_ != Phase::Ready) {
        waiter->finish(ErrorMessage{ErrorCode::Timeout, "connection to " + endpoint() + " lost before the request"});
        return;
      }
      if (pool && !fill_pool_id(request, *pool, *waiter)) return;
      if (is_barrier) {
        const auto& arrive = std::get<protocol::BarrierArrive>(request);
        barrier_waiters_[id] = {arrive.group, arrive.frame, waiter};
      }
      pending_[id] = {std::move(on_reply), waiter};
      // t1 is taken here, on the thread that sends, as t4 is on the thread that
      // receives: a stamp on the caller's thread would add the hand-over to the I/O
      // thread to one leg only and skew the offset by half of it.
      if (auto* ping = std::get_if<protocol::ClockPing>(&request)) ping->t1 = protocol::steady_now_ns();
      send({id, std::move(request)});
    });
    if (future.wait_until(deadline) != std::future_status::ready) {
      asio::post(io_, [this, id] {
        pending_.erase(id);
        barrier_waiters_.erase(id);
      });
      throw ProtocolError(ErrorCode::Timeout, "no reply to " + what + " from " + endpoint() + " within " +
                                                  std::to_string(timeout.count()) + " ms");
    }
    auto reply = future.get();
    if (const auto* error = std::get_if<ErrorMessage>(&reply)) throw ProtocolError(error->code, error->message);
    return reply;
  }

  bool fill_pool_id(Message& request, const std::string& pool, Waiter& waiter) {
    const auto it = pools_.find(pool);
    if (it == pools_.end() || !it->second.attached) {
      waiter.finish(ErrorMessage{ErrorCode::UnknownPool,
                                 "pool '" + pool + "' is not attached on this connection; attach or allocate it first"});
      return false;
    }
    std::visit(
        [&](auto& message) {
          if constexpr (requires { message.pool_id; }) message.pool_id = it->second.info.pool_id;
        },
        request);
    return true;
  }

  // --- I/O thread: connection lifecycle ---

  void start_attempt() {
    if (phase_ == Phase::Closed) return;
    ++generation_;
    phase_ = Phase::Connecting;
    boost::system::error_code ignored;
    socket_.close(ignored);
    socket_ = tcp::socket(io_);
    read_filled_ = 0;
    write_queue_.clear();
    writing_ = false;
    arm_phase_timer(options_.connect_timeout, "connecting to " + endpoint());
    const auto generation = generation_;
    resolver_.async_resolve(
        options_.host, std::to_string(options_.port),
        [this, generation](const boost::system::error_code& ec, const tcp::resolver::results_type& results) {
          if (generation != generation_) return;
          if (ec) return connection_failed({ErrorCode::Timeout, "cannot resolve " + endpoint() + ": " + ec.message()});
          asio::async_connect(socket_, results,
                              [this, generation](const boost::system::error_code& error, const tcp::endpoint&) {
                                if (generation != generation_) return;
                                if (error) {
                                  return connection_failed(
                                      {ErrorCode::Timeout, "cannot connect to " + endpoint() + ": " + error.message()});
                                }
                                boost::system::error_code ignored_option;
                                socket_.set_option(tcp::no_delay(true), ignored_option);
                                phase_ = Phase::AwaitChallenge;
                                start_read();
                              });
        });
  }

  void arm_phase_timer(std::chrono::milliseconds duration, std::string what) {
    phase_timer_.expires_after(duration);
    const auto generation = generation_;
    phase_timer_.async_wait([this, generation, duration, what = std::move(what)](const boost::system::error_code& ec) {
      if (ec || generation != generation_) return;
      connection_failed({ErrorCode::Timeout, what + " took longer than " + std::to_string(duration.count()) + " ms"});
    });
  }

  void connection_failed(const protocol::Error& why) {
    if (phase_ == Phase::Closed) return;
    const bool was_ready = phase_ == Phase::Ready;
    ++generation_;
    phase_ = Phase::Idle;
    boost::system::error_code ignored;
    socket_.close(ignored);
    phase_timer_.cancel();
    subscribed_by_id_.clear();
    fail_outstanding(ErrorMessage{ErrorCode::Timeout, "connection to " + endpoint() + " lost before the reply (" +
                                                          why.message + ")"});
    {
      std::lock_guard lock(state_mutex_);
      ready_ = false;
      last_error_ = std::string(protocol::error_code_name(why.code)) + ": " + why.message;
      if (!ever_connected_ || !options_.reconnect) gave_up_ = true;
    }
    state_cv_.notify_all();
    if (!ever_connected_) {
      // The first attempt reports to connect(); the caller decides what to do.
      phase_ = Phase::Closed;
      if (connect_waiter_) connect_waiter_->finish(ErrorMessage{why.code, why.message});
      return;
    }
    if (was_ready) {
      spdlog::warn("aquapool client '{}': disconnected from {}: {}", options_.client_name, endpoint(), why.message);
      emit({ConnectionState::Disconnected, why.message, false});
    } else {
      spdlog::debug("aquapool client '{}': reconnect to {} failed: {}", options_.client_name, endpoint(), why.message);
    }
    if (!options_.reconnect) return;
    backoff_timer_.expires_after(backoff_);
    const auto generation = generation_;
    backoff_timer_.async_wait([this, generation](const boost::system::error_code& ec) {
      if (ec || generation != generation_) return;
      emit({ConnectionState::Connecting, "reconnecting to " + endpoint(), false});
      start_attempt();
    });
    backoff_ = std::min(backoff_ * 2, options_.backoff_max);
  }

  void fail_outstanding(const ErrorMessage& error) {
    for (auto& [id, pending] : pending_) {
      if (pending.waiter) pending.waiter->finish(error);
    }
    pending_.clear();
    for (auto& [id, barrier] : barrier_waiters_) barrier.waiter->finish(error);
    barrier_waiters_.clear();
  }

  void become_ready() {
    phase_ = Phase::Ready;
    phase_timer_.cancel();
    backoff_ = options_.backoff_initial;
    const bool reconnected = ever_connected_;
    ever_connected_ = true;
    {
      std::lock_guard lock(state_mutex_);
      ready_ = true;
      last_error_.clear();
    }
    state_cv_.notify_all();
    if (reconnected) spdlog::info("aquapool client '{}': reconnected to {}", options_.client_name, endpoint());
    emit({ConnectionState::Connected, "connected to " + endpoint(), reconnected});
    if (connect_waiter_) {
      connect_waiter_->finish(protocol::Ack{});
      connect_waiter_.reset();
    }
  }

  void emit(const ConnectionEvent& event) {
    std::function<void(const ConnectionEvent&)> handler;
    {
      std::lock_guard lock(state_mutex_);
      handler = connection_handler_;
    }
    if (handler) run_handler("connection handler", [&] { handler(event); });
  }

  template <typename F>
  void run_handler(std::string_view what, F&& call_handler) {
    // A throwing handler must not take the I/O thread (and every other pool) down.
    try {
      call_handler();
    } catch (const std::exception& e) {
      spdlog::error("aquapool client '{}': {} threw: {}", options_.client_name, what, e.what());
    }
  }

  void shut_down(const std::shared_ptr<Waiter>& waiter) {
    fail_outstanding(ErrorMessage{ErrorCode::ShuttingDown, "the client is closing"});
    if (connect_waiter_) connect_waiter_->finish(ErrorMessage{ErrorCode::ShuttingDown, "the client is closing"});
    const bool open = phase_ == Phase::Ready || phase_ == Phase::Resyncing;
    phase_ = Phase::Closed;
    ++generation_;
    phase_timer_.cancel();
    backoff_timer_.cancel();
    pool_retry_timer_.cancel();
    resolver_.cancel();
    close_waiter_ = waiter;
    if (open) {
      // Bye, then close once it is written (tracked by the close waiter).
      protocol::encode({0, protocol::Bye{}}, write_queue_.emplace_back());
      if (!writing_) write_next(generation_);
    } else {
      finish_close();
    }
  }

  void finish_close() {
    boost::system::error_code ignored;
    socket_.shutdown(tcp::socket::shutdown_both, ignored);
    socket_.close(ignored);
    work_.reset();
    if (close_waiter_) close_waiter_->finish(protocol::Ack{});
  }

  // --- I/O thread: framing ---

  void send(const protocol::Envelope& envelope) {
    protocol::encode(envelope, write_queue_.emplace_back());
    if (!writing_) write_next(generation_);
  }

  void write_next(std::uint64_t generation) {
    writing_ = true;
    asio::async_write(socket_, asio::buffer(write_queue_.front()),
                      [this, generation](const boost::system::error_code& ec, std::size_t) {
                        if (phase_ == Phase::Closed) {
                          if (ec || write_queue_.size() <= 1) return finish_close();
                          write_queue_.pop_front();
                          return write_next(generation);
                        }
                        if (generation != generation_) return;
                        if (ec) return connection_failed({ErrorCode::Timeout, "write failed: " + ec.message()});
                        write_queue_.pop_front();
                        if (write_queue_.empty()) {
                          writing_ = false;
                        } else {
                          write_next(generation);
                        }
                      });
  }

  void start_read() {
    static constexpr std::size_t kReadChunk = 64 * 1024;
    if (read_buffer_.size() < read_filled_ + kReadChunk) read_buffer_.resize(read_filled_ + kReadChunk);
    const auto generation = generation_;
    socket_.async_read_some(
        asio::buffer(read_buffer_.data() + read_filled_, read_buffer_.size() - read_filled_),
        [this, generation](const boost::system::error_code& ec, std::size_t n) {
          if (generation != generation_) return;
          if (ec) {
            const auto reason = ec == asio::error::eof ? std::string("the server closed the connection")
                                                       : "read failed: " + ec.message();
            return connection_failed({ErrorCode::Timeout, reason});
          }
          read_filled_ += n;
          if (!drain_frames(generation)) return;
          start_read();
        });
  }

  // Decodes every complete frame in the buffer; false when the connection failed.
  bool drain_frames(std::uint64_t generation) {
    std::size_t offset = 0;
    const protocol::DecodeLimits limits{options_.max_message_size};
    while (true) {
      auto result = protocol::decode(std::span(read_buffer_.data() + offset, read_filled_ - offset), limits);
      if (result.status == protocol::DecodeStatus::NeedMore) break;
      if (result.status == protocol::DecodeStatus::Bad) {
        connection_failed({result.error.code, "the server sent a bad frame: " + result.error.message});
        return false;
      }
      offset += result.consumed;
      on_message(std::move(result.envelope));
      if (generation != generation_) return false;
    }
    std::copy(read_buffer_.begin() + static_cast<std::ptrdiff_t>(offset),
              read_buffer_.begin() + static_cast<std::ptrdiff_t>(read_filled_), read_buffer_.begin());
    read_filled_ -= offset;
    return true;
  }

  // --- I/O thread: messages ---

  void on_message(protocol::Envelope envelope) {
    switch (phase_) {
      case Phase::AwaitChallenge: return on_challenge(envelope.message);
      case Phase::AwaitWelcome: return on_welcome(envelope.message);
      case Phase::Resyncing:
      case Phase::Ready: return on_session_message(envelope);
      default: return;
    }
  }

  void on_challenge(const Message& message) {
    if (const auto* error = std::get_if<ErrorMessage>(&message)) {
      return connection_failed({error->code, "the server refused the connection: " + error->message});
    }
    const auto* challenge = std::get_if<protocol::Challenge>(&message);
    if (challenge == nullptr) {
      return connection_failed({ErrorCode::UnexpectedMessage, "expected Challenge, got " + type_name(message)});
    }
    server_nonce_ = challenge->server_nonce;
    client_nonce_ = random_nonce();
    protocol::Handshake handshake{options_.client_name, options_.role, client_nonce_, {}};
    handshake.proof =
        protocol::client_proof(options_.token, server_nonce_, client_nonce_, options_.client_name, options_.role);
    phase_ = Phase::AwaitWelcome;
    send({next_request_id_.fetch_add(1), std::move(handshake)});
  }

  void on_welcome(const Message& message) {
    if (const auto* error = std::get_if<ErrorMessage>(&message)) {
      return connection_failed({error->code, "the server refused the handshake: " + error->message});
    }
    const auto* welcome = std::get_if<protocol::Welcome>(&message);
    if (welcome == nullptr) {
      return connection_failed({ErrorCode::UnexpectedMessage, "expected Welcome, got " + type_name(message)});
    }
    if (welcome->server_proof != protocol::server_proof(options_.token, client_nonce_, server_nonce_)) {
      return connection_failed(
          {ErrorCode::AuthFailed, "the server at " + endpoint() + " could not prove it holds the same token"});
    }
    start_resync();
  }

  void on_session_message(const protocol::Envelope& envelope) {
    if (const auto* update = std::get_if<protocol::Update>(&envelope.message)) {
      const auto it = subscribed_by_id_.find(update->pool_id);
      if (it == subscribed_by_id_.end()) return;  // an update in flight when we unsubscribed
      const auto subscription = it->second;
      subscription->held_version = std::max(subscription->held_version, update->version);
      return run_handler("update handler", [&] { subscription->handlers.on_update(*update); });
    }
    if (const auto* release = std::get_if<protocol::BarrierRelease>(&envelope.message)) release_barrier(*release);
    if (envelope.request_id == 0) {
      if (const auto* error = std::get_if<ErrorMessage>(&envelope.message)) {
        spdlog::warn("aquapool client '{}': server error: {}: {}", options_.client_name,
                     protocol::error_code_name(error->code), error->message);
      }
      return;
    }
    const auto it = pending_.find(envelope.request_id);
    if (it == pending_.end()) return;  // its caller timed out and left
    auto pending = std::move(it->second);
    pending_.erase(it);
    if (pending.on_reply) run_handler("reply handler", [&] { pending.on_reply(envelope.message); });
    const auto barrier = barrier_waiters_.find(envelope.request_id);
    if (barrier != barrier_waiters_.end()) {
      // An arrival's reply only ends the wait if it is the release or an error; the
      // release normally comes as a push to the whole group.
      if (!std::holds_alternative<ErrorMessage>(envelope.message)) return;
      barrier_waiters_.erase(barrier);
    }
    if (pending.waiter) pending.waiter->finish(envelope.message);
  }

  void release_barrier(const protocol::BarrierRelease& release) {
    for (auto it = barrier_waiters_.begin(); it != barrier_waiters_.end();) {
      // A release of a later frame (the group was ahead of this member) ends the
      // wait as well: the member continues from the frame it names.
      if (it->second.group == release.group && it->second.frame <= release.frame) {
        it->second.waiter->finish(release);
        pending_.erase(it->first);
        it = barrier_waiters_.erase(it);
      } else {
        ++it;
      }
    }
  }

  // --- I/O thread: resync after (re)connecting ---

  void start_resync() {
    phase_ = Phase::Resyncing;
    arm_phase_timer(options_.request_timeout, "re-attaching pools on " + endpoint());
    pool_retry_delay_ = options_.backoff_initial;
    for (auto& [name, entry] : pools_) entry.attached = false;
    if (!reattach_missing_pools()) become_ready();
  }

  // Attaches (or re-allocates) every pool not attached on this connection, and
  // resubscribes those subscribed; false when there was none.
  bool reattach_missing_pools() {
    resync_outstanding_ = 0;
    for (const auto& [name, entry] : pools_) {
      if (entry.attached) continue;
      Message request = entry.allocated ? Message{*entry.allocated} : Message{protocol::Attach{name}};
      send_internal(std::move(request), [this, name](const Message& reply) { on_resync_attached(name, reply); });
      ++resync_outstanding_;
    }
    return resync_outstanding_ > 0;
  }

  void send_internal(Message request, std::function<void(const Message&)> on_reply) {
    auto id = next_request_id_.fetch_add(1);
    if (id == 0) id = next_request_id_.fetch_add(1);
    pending_[id] = {std::move(on_reply), nullptr};
    send({id, std::move(request)});
  }

  void on_resync_attached(const std::string& name, const Message& reply) {
    auto& entry = pools_[name];
    if (const auto* info = std::get_if<protocol::PoolInfo>(&reply)) {
      entry.info = *info;
      entry.attached = true;
      if (const auto& sub = entry.subscription) {
        send_internal(protocol::Resume{info->pool_id, sub->history_id, sub->held_version},
                      [this, name](const Message& resumed) { on_resync_resumed(name, resumed); });
        return;
      }
    } else {
      spdlog::warn("aquapool client '{}': pool '{}' could not be re-attached on {}: {}; retrying",
                   options_.client_name, name, endpoint(), describe(reply));
    }
    resync_step_done();
  }

  void on_resync_resumed(const std::string& name, const Message& reply) {
    auto& entry = pools_[name];
    const auto* resumed = std::get_if<protocol::Resumed>(&reply);
    if (resumed && entry.subscription) {
      const auto sub = entry.subscription;
      subscribed_by_id_[entry.info.pool_id] = sub;
      sub->history_id = resumed->history_id;
      if (resumed->mode == protocol::ResumeMode::Changes) {
        spdlog::info("aquapool client '{}': resumed '{}' at version {} from {}: {} commits, {} changed ranges",
                     options_.client_name, name, resumed->update.version, resumed->held_version,
                     resumed->update.commits, resumed->update.ranges.size());
        sub->held_version = std::max(sub->held_version, resumed->update.version);
        run_handler("update handler", [&] { sub->handlers.on_update(resumed->update); });
      } else {
        spdlog::info("aquapool client '{}': '{}' resumed with a full snapshot at version {} (the server has no "
                     "history back to version {})",
                     options_.client_name, name, resumed->update.version, resumed->held_version);
        const auto snapshot = as_snapshot(entry.info, resumed->update);
        sub->held_version = snapshot.pool.version;
        run_handler("snapshot of '" + name + "'", [&] { sub->handlers.on_snapshot(snapshot, true); });
      }
    } else if (!resumed) {
      entry.attached = false;  // try the whole pool again
      spdlog::warn("aquapool client '{}': could not resubscribe to '{}' on {}: {}; retrying", options_.client_name,
                   name, endpoint(), describe(reply));
    }
    resync_step_done();
  }

  void resync_step_done() {
    if (--resync_outstanding_ != 0) return;
    if (phase_ == Phase::Resyncing) become_ready();
    const bool missing = std::any_of(pools_.begin(), pools_.end(), [](const auto& p) { return !p.second.attached; });
    if (missing) retry_missing_pools_later();
  }

  // A restarted server without journal may not have a pool until its writer
  // allocates it again, so pools that failed are retried with backoff while the
  // rest of the connection works.
  void retry_missing_pools_later() {
    pool_retry_timer_.expires_after(pool_retry_delay_);
    pool_retry_delay_ = std::min(pool_retry_delay_ * 2, options_.backoff_max);
    const auto generation = generation_;
    pool_retry_timer_.async_wait([this, generation](const boost::system::error_code& ec) {
      if (ec || generation != generation_) return;
      reattach_missing_pools();
    });
  }

  static std::string describe(const Message& message) {
    if (const auto* error = std::get_if<ErrorMessage>(&message)) {
      return std::string(protocol::error_code_name(error->code)) + ": " + error->message;
    }
    return "unexpected " + type_name(message);
  }
};

TcpTransport::TcpTransport(TransportOptions options) : session_(std::make_unique<Session>(std::move(options))) {}

TcpTransport::~TcpTransport() = default;

void TcpTransport::connect() { session_->connect(); }
void TcpTransport::close() { session_->close(); }
bool TcpTransport::connected() const { return session_->connected(); }

void TcpTransport::set_connection_handler(std::function<void(const ConnectionEvent&)> handler) {
  session_->set_connection_handler(std::move(handler));
}

protocol::PoolInfo TcpTransport::allocate(const protocol::Allocate& request) {
  return session_->call<protocol::PoolInfo>(request, std::nullopt, [this, request](const Message& reply) {
    if (const auto* info = std::get_if<protocol::PoolInfo>(&reply)) session_->remember_pool(*info, request);
  });
}

protocol::PoolInfo TcpTransport::attach(const std::string& pool) {
  return session_->call<protocol::PoolInfo>(protocol::Attach{pool}, std::nullopt, [this](const Message& reply) {
    if (const auto* info = std::get_if<protocol::PoolInfo>(&reply)) session_->remember_pool(*info, std::nullopt);
  });
}

std::vector<protocol::PoolInfo> TcpTransport::list_pools() {
  return session_->call<protocol::PoolList>(protocol::ListPools{}).pools;
}

std::vector<protocol::StatsEntry> TcpTransport::stats() {
  return session_->call<protocol::Stats>(protocol::StatsRequest{}).entries;
}

void TcpTransport::subscribe(const std::string& pool, SubscriptionHandlers handlers) {
  session_->subscribe(pool, std::move(handlers));
}

void TcpTransport::unsubscribe(const std::string& pool) { session_->unsubscribe(pool); }

protocol::WriteAck TcpTransport::write(const std::string& pool, std::int64_t present_at_ns,
                                       std::vector<protocol::ElementRange> ranges) {
  return session_->call<protocol::WriteAck>(protocol::WriteBatch{0, present_at_ns, std::move(ranges)}, pool);
}

ClockSample TcpTransport::clock_ping() { return session_->clock_ping(); }

std::optional<protocol::BarrierRelease> TcpTransport::barrier(const protocol::BarrierArrive& arrive,
                                                              std::chrono::milliseconds timeout) {
  return session_->barrier(arrive, timeout);
}

}  // namespace aquapool::client
