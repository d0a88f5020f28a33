#include "client/tcp_transport.hpp"

#include <spdlog/spdlog.h>

#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#include "client/tcp/client_handshake.hpp"
#include "client/tcp/connection.hpp"
#include "client/tcp/direct_calls.hpp"
#include "client/tcp/event_loop.hpp"
#include "client/tcp/ready_gate.hpp"
#include "client/tcp/request_table.hpp"
#include "client/tcp/resync.hpp"
#include "protocol/auth_proof.hpp"
#include "protocol/clock_domain.hpp"
#include "protocol/steady_clock.hpp"

namespace aquapool::client {

using protocol::ErrorCode;
using protocol::ErrorMessage;
using protocol::Message;
using protocol::ProtocolError;
using Clock = std::chrono::steady_clock;

namespace {

// How long past its deadline a caller waits for the I/O thread to end its request:
// only a handler that blocks the I/O thread makes a caller wait that long.
constexpr std::chrono::milliseconds kIoThreadGrace{1000};

std::string type_name(const Message& message) {
  return std::string(protocol::message_type_name(protocol::type_of(message)));
}

// A direct call whose reply another reader brings (tcp::Connection::Call::Pending):
// settled when the caller stops waiting for it, however it stops.
class PendingReply {
 public:
  explicit PendingReply(std::shared_ptr<tcp::Connection> connection) : connection_(std::move(connection)) {}
  ~PendingReply() {
    if (connection_) connection_->reply_settled();
  }
  PendingReply(const PendingReply&) = delete;
  PendingReply& operator=(const PendingReply&) = delete;

 private:
  std::shared_ptr<tcp::Connection> connection_;
};

}  // namespace

// The wiring of the parts in client/tcp/: the I/O thread and its phases (connect,
// handshake, resync, ready; backoff after a drop), the blocking calls of caller
// threads, and what goes where: frames from the Connection to the handshake, the
// request table, the resync machine or the subscription handlers.
class TcpTransport::Session {
 public:
  using OnReply = std::function<void(const Message&)>;

  explicit Session(TransportOptions options)
      : options_(std::move(options)),
        peer_(options_.host + ":" + std::to_string(options_.port)),
        phase_timer_(loop_),
        backoff_timer_(loop_),
        pool_retry_timer_(loop_),
        request_timer_(loop_),
        keepalive_timer_(loop_),
        gate_(peer_),
        backoff_(options_.backoff_initial),
        requests_(peer_),
        resync_(options_.backoff_initial, options_.backoff_max),
        thread_([this] { run(); }) {}

  ~Session() {
    close();
    loop_.stop();
    thread_.join();
  }

  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  void connect() {
    check_not_io_thread("connect");
    auto reply = std::make_shared<tcp::Reply>();
    loop_.post([this, reply] {
      connect_reply_ = reply;
      start_attempt();
    });
    // The I/O thread bounds each phase itself; this is only a hang guard.
    const auto outcome =
        reply->wait_until(Clock::now() + options_.connect_timeout + options_.request_timeout + kIoThreadGrace);
    if (!outcome) throw ProtocolError(ErrorCode::Timeout, "no answer while connecting to " + peer_);
    if (const auto* error = std::get_if<ErrorMessage>(&*outcome)) throw ProtocolError(error->code, error->message);
  }

  void close() {
    if (!gate_.close()) return;
    if (std::this_thread::get_id() == thread_.get_id()) return;
    auto reply = std::make_shared<tcp::Reply>();
    loop_.post([this, reply] { shut_down(reply); });
    // A peer that stops reading must not hold the close up: past this, the
    // destructor stops the event loop anyway.
    reply->wait_until(Clock::now() + std::chrono::milliseconds(500));
  }

  bool connected() const { return gate_.is_open(); }

  void set_connection_handler(std::function<void(const ConnectionEvent&)> handler) {
    std::lock_guard lock(handler_mutex_);
    connection_handler_ = std::move(handler);
  }

  // --- blocking requests (caller threads) ---

  // `on_reply` runs on the I/O thread with whatever ended the request (the server's
  // reply, or the local failure as an ErrorMessage), before the caller wakes.
  template <typename Reply>
  Reply call(Message request, std::optional<std::string> pool = std::nullopt, OnReply on_reply = {}) {
    const auto what = type_name(request);
    auto reply = request_and_wait(std::move(request), std::move(pool), std::move(on_reply), options_.request_timeout);
    if (auto* typed = std::get_if<Reply>(&reply)) return std::move(*typed);
    throw ProtocolError(ErrorCode::UnexpectedMessage, "server answered " + what + " with " + type_name(reply));
  }

  // I/O thread: an Allocate or Attach was answered.
  void remember_pool(const protocol::PoolInfo& info, std::optional<protocol::Allocate> allocated) {
    resync_.attached(info, std::move(allocated));
  }

  void subscribe(const std::string& pool, SubscriptionHandlers handlers) {
    // A Resume with no history: the server answers with a full snapshot and its
    // history id, which the next Resume (after a reconnect) sends back. Delivered on
    // the I/O thread before the next message is read, so no update of this
    // subscription can slip past the snapshot.
    call<protocol::Resumed>(protocol::Resume{}, pool, [this, pool, handlers](const Message& reply) {
      const auto* resumed = std::get_if<protocol::Resumed>(&reply);
      if (resumed == nullptr) return;
      const auto delivery = resync_.subscribed(pool, handlers, *resumed);
      run_handler("snapshot of '" + pool + "'", [&] { delivery.raise(); });
    });
  }

  void unsubscribe(const std::string& pool) {
    call<protocol::Ack>(protocol::Unsubscribe{}, pool, [this, pool](const Message& reply) {
      if (std::holds_alternative<protocol::Ack>(reply)) resync_.unsubscribed(pool);
    });
  }

  ClockSample clock_ping() {
    auto t4 = std::make_shared<std::int64_t>(0);
    const auto pong = call<protocol::ClockPong>(protocol::ClockPing{}, std::nullopt,
                                                [t4](const Message&) { *t4 = protocol::steady_now_ns(); });
    return {pong.t1, pong.t2, pong.t3, *t4, protocol::same_clock(pong.clock_domain, protocol::this_clock_domain())};
  }

  std::optional<protocol::BarrierRelease> barrier(const protocol::BarrierArrive& arrive,
                                                  std::chrono::milliseconds timeout) {
    try {
      auto reply = request_and_wait(arrive, std::nullopt, {}, timeout,
                                    tcp::RequestTable::AwaitedRelease{arrive.group, arrive.frame});
      if (auto* release = std::get_if<protocol::BarrierRelease>(&reply)) return std::move(*release);
      throw ProtocolError(ErrorCode::UnexpectedMessage, "server answered BarrierArrive with " + type_name(reply));
    } catch (const ProtocolError& error) {
      if (error.code() == ErrorCode::Timeout && connected()) return std::nullopt;
      throw;
    }
  }

 private:
  enum class Phase { Idle, Connecting, AwaitChallenge, AwaitWelcome, Resyncing, Ready, Closed };

  TransportOptions options_;
  std::string peer_;
  tcp::EventLoop loop_;
  tcp::EventLoop::Timer phase_timer_;
  tcp::EventLoop::Timer backoff_timer_;
  tcp::EventLoop::Timer pool_retry_timer_;
  tcp::EventLoop::Timer request_timer_;
  tcp::EventLoop::Timer keepalive_timer_;

  // Shared with caller threads.
  tcp::ReadyGate gate_;
  tcp::DirectCalls direct_calls_;
  // Where a caller sends a request itself: the ready connection, and the ids its pools
  // have on it, learnt from the first request to each through the I/O thread. Empty
  // while not ready; ids die with the connection they were given on.
  struct DirectRoute {
    std::shared_ptr<tcp::Connection> connection;
    std::unordered_map<std::string, std::uint32_t> pool_ids;
  };
  std::mutex route_mutex_;
  DirectRoute route_;
  std::mutex handler_mutex_;
  std::function<void(const ConnectionEvent&)> connection_handler_;

  // I/O thread only.
  Phase phase_ = Phase::Idle;
  bool ever_connected_ = false;
  std::chrono::milliseconds backoff_;
  std::shared_ptr<tcp::Reply> connect_reply_;
  std::shared_ptr<tcp::Connection> connection_;  // the current attempt's
  std::optional<tcp::ClientHandshake> handshake_;
  tcp::RequestTable requests_;
  std::optional<Clock::time_point> request_timer_at_;
  // A third of the idle timeout the server's Welcome gave; zero: it has none.
  std::chrono::milliseconds keepalive_every_{0};
  tcp::Resync resync_;

  std::thread thread_;  // last: starts once everything above exists

  void run() {
    try {
      loop_.run();
    } catch (const std::exception& e) {
      spdlog::critical("aquapool client I/O thread stopped: {}", e.what());
    }
  }

  void check_not_io_thread(std::string_view what) const {
    if (std::this_thread::get_id() == thread_.get_id()) {
      throw std::logic_error(std::string(what) +
                             " called from a transport handler; handlers run on the I/O thread and must not block");
    }
  }

  // Sends `request` once connected and waits for its reply, at most `timeout` from
  // now. `pool` names the pool whose current id is filled in on the I/O thread (ids
  // change across reconnects).
  Message request_and_wait(Message request, std::optional<std::string> pool, OnReply on_reply,
                           std::chrono::milliseconds timeout,
                           std::optional<tcp::RequestTable::AwaitedRelease> release = std::nullopt) {
    const auto what = type_name(request);
    check_not_io_thread(what);
    const auto started = Clock::now();
    gate_.wait(started + options_.request_timeout, options_.request_timeout, what);
    if (!on_reply && !release) {
      if (auto reply = call_directly(request, pool, what, started, timeout)) return checked(std::move(*reply));
    }
    auto reply = std::make_shared<tcp::Reply>();
    loop_.post([this, what, started, timeout, reply, request = std::move(request), pool = std::move(pool),
                on_reply = std::move(on_reply), release = std::move(release)]() mutable {
      if (phase_ != Phase::Ready) {
        reply->set(ErrorMessage{ErrorCode::ConnectionClosed, "connection to " + peer_ + " lost before the request"});
        return;
      }
      if (pool && !fill_pool_id(request, *pool, *reply)) return;
      // t1 is taken here, on the thread that sends, as t4 is on the thread that
      // receives: a stamp on the caller's thread would add the hand-over to the I/O
      // thread to one leg only and skew the offset by half of it.
      if (auto* ping = std::get_if<protocol::ClockPing>(&request)) ping->t1 = protocol::steady_now_ns();
      auto done = [this, reply, on_reply = std::move(on_reply)](const Message& message) {
        if (on_reply) run_handler("reply handler", [&] { on_reply(message); });
        reply->set(message);
      };
      send_tracked(std::move(request), {what, timeout, std::move(done), std::move(release)}, started);
    });
    auto message = reply->wait_until(started + timeout + kIoThreadGrace);
    if (!message) throw timed_out(what, timeout);
    return checked(std::move(*message));
  }

  // The fast way for a request nothing on the I/O thread needs to see: the caller
  // sends it itself and reads its reply itself (tcp::Connection::call_now), or the I/O
  // thread hands the reply over when it was the one reading. Nothing when it cannot go
  // this way (the route is down, the pool's id is not known yet, a write is held up):
  // then the request goes through the I/O thread, in order behind what is queued there.
  std::optional<Message> call_directly(Message& request, const std::optional<std::string>& pool,
                                       const std::string& what, Clock::time_point started,
                                       std::chrono::milliseconds timeout) {
    std::shared_ptr<tcp::Connection> connection;
    std::uint32_t pool_id = 0;
    {
      std::lock_guard lock(route_mutex_);
      if (!route_.connection) return std::nullopt;
      if (pool) {
        const auto it = route_.pool_ids.find(*pool);
        if (it == route_.pool_ids.end()) return std::nullopt;
        pool_id = it->second;
      }
      connection = route_.connection;
    }
    if (pool) set_pool_id(request, pool_id);
    auto reply = std::make_shared<tcp::Reply>();
    protocol::Envelope envelope{direct_calls_.add(reply), std::move(request)};
    auto frame = protocol::encode(envelope);
    // The caller reads its reply itself unless another thread is reading: one wake-up,
    // not two.
    const auto deadline = started + timeout;
    const auto call = connection->call_now(
        frame, [this](protocol::Envelope& arrived) { return take_direct_reply(arrived); },
        [&reply] { return reply->is_set(); }, deadline);
    if (call == tcp::Connection::Call::NotSent && direct_calls_.forget(envelope.request_id)) {
      request = std::move(envelope.message);
      return std::nullopt;
    }
    // A reply left to another reader keeps the connection reading until the wait ends,
    // however it ends.
    const PendingReply pending(call == tcp::Connection::Call::Pending ? connection : nullptr);
    // Sent, or failed with the connection meanwhile: either way the reply comes.
    auto message = reply->wait_until(deadline);
    if (!message && direct_calls_.forget(envelope.request_id)) throw timed_out(what, timeout);
    // Taken just as the deadline passed: it is being set.
    if (!message) message = reply->wait_until(Clock::now() + kIoThreadGrace);
    if (!message) throw timed_out(what, timeout);
    return message;
  }

  ProtocolError timed_out(const std::string& what, std::chrono::milliseconds timeout) const {
    return ProtocolError(ErrorCode::Timeout, "no reply to " + what + " from " + peer_ + " within " +
                                                 std::to_string(timeout.count()) + " ms");
  }

  static Message checked(Message reply) {
    if (const auto* error = std::get_if<ErrorMessage>(&reply)) throw ProtocolError(error->code, error->message);
    return reply;
  }

  static void set_pool_id(Message& request, std::uint32_t pool_id) {
    std::visit(
        [&](auto& message) {
          if constexpr (requires { message.pool_id; }) message.pool_id = pool_id;
        },
        request);
  }

  bool fill_pool_id(Message& request, const std::string& pool, tcp::Reply& reply) {
    const auto pool_id = resync_.pool_id(pool);
    if (!pool_id) {
      const auto why = "pool '" + pool + "' is not attached on this connection; attach or allocate it first";
      reply.set(ErrorMessage{ErrorCode::UnknownPool, why});
      return false;
    }
    set_pool_id(request, *pool_id);
    // Later requests to this pool may take the direct route.
    std::lock_guard lock(route_mutex_);
    if (route_.connection == connection_) route_.pool_ids.emplace(pool, *pool_id);
    return true;
  }

  // I/O thread: sends `request`, its reply awaited in the request table as `entry` says.
  void send_tracked(Message request, tcp::RequestTable::Request entry, Clock::time_point started) {
    const auto id = requests_.add(std::move(entry), started);
    connection_->send({id, std::move(request)});
    schedule_expiry();
    update_reads();
  }

  // One timer wakes the request table at its next deadline.
  void schedule_expiry() {
    const auto next = requests_.next_deadline();
    if (!next || (request_timer_at_ && *request_timer_at_ <= *next)) return;
    request_timer_at_ = *next;
    request_timer_.arm(*next, [this] {
      request_timer_at_.reset();
      requests_.expire(Clock::now());
      schedule_expiry();
      update_reads();
    });
  }

  // --- I/O thread: connection phases ---

  void start_attempt() {
    if (phase_ == Phase::Closed) return;
    phase_ = Phase::Connecting;
    handshake_.reset();
    connection_ = std::make_shared<tcp::Connection>(
        loop_, tcp::Connection::Target{options_.host, options_.port, options_.max_message_size},
        tcp::Connection::Handlers{[this] { phase_ = Phase::AwaitChallenge; },
                                  [this](protocol::Envelope&& envelope) { on_message(std::move(envelope)); },
                                  [this](const protocol::Error& why) { connection_failed(why); }});
    arm_phase_timer(options_.connect_timeout, "connecting to " + peer_);
    connection_->start();
  }

  void arm_phase_timer(std::chrono::milliseconds duration, const std::string& what) {
    phase_timer_.arm(Clock::now() + duration, [this, duration, what] {
      connection_failed({ErrorCode::Timeout, what + " took longer than " + std::to_string(duration.count()) + " ms"});
    });
  }

  void on_message(protocol::Envelope&& envelope) {
    switch (phase_) {
      case Phase::AwaitChallenge: on_challenge(envelope.message); break;
      case Phase::AwaitWelcome: on_welcome(envelope.message); break;
      case Phase::Resyncing:
      case Phase::Ready: on_session_message(envelope); break;
      default: return;
    }
    // A reply, a subscription or the end of the resync may change it; an update, the
    // frame a subscriber gets most, does not.
    if (!std::holds_alternative<protocol::Update>(envelope.message)) update_reads();
  }

  void on_challenge(const Message& message) {
    handshake_.emplace(options_.client_name, options_.role, options_.token, protocol::fresh_nonce(), peer_);
    auto answer = handshake_->answer(message);
    if (const auto* refused = std::get_if<protocol::Error>(&answer)) return connection_failed(*refused);
    phase_ = Phase::AwaitWelcome;
    connection_->send({requests_.next_id(), std::get<protocol::Handshake>(std::move(answer))});
  }

  void on_welcome(const Message& message) {
    if (const auto refused = handshake_->check(message)) return connection_failed(*refused);
    phase_ = Phase::Resyncing;
    arm_phase_timer(options_.request_timeout, "re-attaching pools on " + peer_);
    keepalive_every_ = std::chrono::milliseconds(std::get<protocol::Welcome>(message).idle_timeout_ms / 3);
    keep_alive();
    apply(resync_.connected());
  }

  // The server closes a client that sends nothing for its idle timeout. A client that
  // writes, pings its clock or asks anything now and then never meets it; one that only
  // listens (a node on a server with its clock, which needs no pings) sends a ping
  // once it has been silent for a third of it. The pong ends in the request table.
  void keep_alive() {
    if (keepalive_every_ <= std::chrono::milliseconds::zero()) return;
    const auto due = connection_->last_sent() + keepalive_every_;
    if (Clock::now() < due) {
      keepalive_timer_.arm(due, [this] { keep_alive(); });
      return;
    }
    send_tracked(protocol::ClockPing{protocol::steady_now_ns()},
                 {"keep-alive ClockPing", options_.request_timeout, [](const Message&) {}, std::nullopt}, Clock::now());
    keepalive_timer_.arm(Clock::now() + keepalive_every_, [this] { keep_alive(); });
  }

  // The connection reads for the I/O thread while it expects a frame: in the handshake
  // and the resync, while a request it sent is unanswered, and while a pool is
  // subscribed. Otherwise the callers read their replies themselves, and a connection
  // that only writes has no read interest to turn off and on around each call.
  void update_reads() {
    if (!connection_) return;
    connection_->want_reads(phase_ != Phase::Ready || requests_.size() > 0 || resync_.subscribed_any());
  }

  // Any thread that read it: the reply to a request a caller sent itself goes to that
  // caller. False for every other frame.
  bool take_direct_reply(protocol::Envelope& envelope) {
    if (!tcp::DirectCalls::owns(envelope.request_id)) return false;
    direct_calls_.resolve(envelope.request_id, std::move(envelope.message));
    return true;
  }

  void on_session_message(protocol::Envelope& envelope) {
    if (const auto* update = std::get_if<protocol::Update>(&envelope.message)) {
      const auto handlers = resync_.pushed(*update);
      if (handlers) run_handler("update handler", [&] { handlers->on_update(*update); });
      return;
    }
    if (const auto* release = std::get_if<protocol::BarrierRelease>(&envelope.message)) requests_.release(*release);
    if (take_direct_reply(envelope)) return;
    if (envelope.request_id == 0) {
      if (const auto* error = std::get_if<ErrorMessage>(&envelope.message)) {
        spdlog::warn("aquapool client '{}': server error: {}: {}", options_.client_name,
                     protocol::error_code_name(error->code), error->message);
      }
      return;
    }
    requests_.resolve(envelope.request_id, envelope.message);
  }

  // Carries out what the resync machine asks for.
  void apply(tcp::Steps steps) {
    for (const auto& note : steps.notes) {
      if (note.level == tcp::ResyncNote::Level::Warning) {
        spdlog::warn("aquapool client '{}' on {}: {}", options_.client_name, peer_, note.text);
      } else {
        spdlog::info("aquapool client '{}' on {}: {}", options_.client_name, peer_, note.text);
      }
    }
    for (auto& step : steps.send) {
      const bool resume = std::holds_alternative<protocol::Resume>(step.request);
      auto done = [this, pool = step.pool, resume](const Message& reply) {
        apply(resume ? resync_.resume_reply(pool, reply) : resync_.attach_reply(pool, reply));
      };
      const auto what = type_name(step.request);
      send_tracked(std::move(step.request), {what, options_.request_timeout, std::move(done), std::nullopt},
                   Clock::now());
    }
    for (const auto& delivery : steps.deliver) {
      run_handler("resumed subscription of '" + delivery.pool + "'", [&] { delivery.raise(); });
    }
    if (steps.ready) become_ready();
    update_reads();
    if (steps.retry_after) {
      pool_retry_timer_.arm(Clock::now() + *steps.retry_after, [this] { apply(resync_.retry()); });
    }
  }

  void connection_failed(const protocol::Error& why) {
    if (phase_ == Phase::Closed) return;
    const bool was_ready = phase_ == Phase::Ready;
    phase_ = Phase::Idle;
    close_route();
    connection_->close();
    phase_timer_.disarm();
    pool_retry_timer_.disarm();
    keepalive_timer_.disarm();
    // The gate first, so that a caller woken by its failed request finds it shut; the
    // machine next, so that the failed resync requests change nothing.
    gate_.shut(why, /*gave_up=*/!ever_connected_ || !options_.reconnect);
    resync_.closed();
    const ErrorMessage lost{ErrorCode::ConnectionClosed,
                            "connection to " + peer_ + " lost before the reply (" + why.message + ")"};
    requests_.fail_all(lost);
    direct_calls_.fail_all(lost);
    if (!ever_connected_) {
      // The first attempt reports to connect(); the caller decides what to do.
      phase_ = Phase::Closed;
      if (connect_reply_) connect_reply_->set(ErrorMessage{why.code, why.message});
      return;
    }
    if (was_ready) {
      spdlog::warn("aquapool client '{}': disconnected from {}: {}", options_.client_name, peer_, why.message);
      emit({ConnectionState::Disconnected, why.message, false});
    } else {
      spdlog::debug("aquapool client '{}': reconnect to {} failed: {}", options_.client_name, peer_, why.message);
    }
    if (!options_.reconnect) return;
    backoff_timer_.arm(Clock::now() + backoff_, [this] {
      emit({ConnectionState::Connecting, "reconnecting to " + peer_, false});
      start_attempt();
    });
    backoff_ = std::min(backoff_ * 2, options_.backoff_max);
  }

  void become_ready() {
    phase_ = Phase::Ready;
    phase_timer_.disarm();
    backoff_ = options_.backoff_initial;
    const bool reconnected = ever_connected_;
    ever_connected_ = true;
    {
      std::lock_guard lock(route_mutex_);
      route_ = {connection_, {}};
    }
    gate_.open();
    if (reconnected) spdlog::info("aquapool client '{}': reconnected to {}", options_.client_name, peer_);
    emit({ConnectionState::Connected, "connected to " + peer_, reconnected});
    if (connect_reply_) {
      connect_reply_->set(protocol::Ack{});
      connect_reply_.reset();
    }
  }

  void emit(const ConnectionEvent& event) {
    std::function<void(const ConnectionEvent&)> handler;
    {
      std::lock_guard lock(handler_mutex_);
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

  void close_route() {
    std::lock_guard lock(route_mutex_);
    route_ = {};
  }

  void shut_down(const std::shared_ptr<tcp::Reply>& reply) {
    const bool open = phase_ == Phase::Ready || phase_ == Phase::Resyncing;
    phase_ = Phase::Closed;
    close_route();
    for (auto* timer : {&phase_timer_, &backoff_timer_, &pool_retry_timer_, &request_timer_, &keepalive_timer_}) {
      timer->disarm();
    }
    resync_.closed();
    const ErrorMessage closing{ErrorCode::ShuttingDown, "the client is closing"};
    requests_.fail_all(closing);
    direct_calls_.fail_all(closing);
    if (connect_reply_) connect_reply_->set(closing);
    // The loop runs on until the destructor stops it: a request posted meanwhile still
    // gets its answer (the client is closing).
    auto closed = [reply] { reply->set(protocol::Ack{}); };
    if (connection_ && open) return connection_->finish({0, protocol::Bye{}}, std::move(closed));
    if (connection_) connection_->close();
    closed();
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
