#include "server/session.hpp"

#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>
#include <algorithm>
#include <cstring>
#include <limits>
#include <spdlog/spdlog.h>

#include "protocol/byte_io.hpp"
#include "protocol/codec.hpp"
#include "protocol/access_rights.hpp"
#include "protocol/auth_proof.hpp"
#include "protocol/steady_clock.hpp"
#include "server/authenticator.hpp"
#include "server/barrier_service.hpp"
#include "server/metrics.hpp"
#include "server/session_manager.hpp"

namespace aquapool::server {

namespace asio = boost::asio;
using protocol::ErrorCode;

namespace {

constexpr std::size_t kReadChunk = 64 * 1024;
// Replies a client may have outstanding before the session stops reading from it
// (by count, and by bytes: a few queued snapshots of a big pool are enough).
constexpr std::size_t kMaxQueuedReplies = 32;
constexpr std::size_t kMaxQueuedMessages = 2;  // of the max message size
// How long a closing connection waits for the peer's last bytes before it closes:
// closing with unread input makes the kernel send a reset, which can destroy the
// Error we just sent before the peer reads it.
constexpr std::chrono::milliseconds kLinger{2000};
constexpr std::size_t kMaxErrorText = 1024;

std::int64_t ns(std::chrono::milliseconds ms) { return std::chrono::nanoseconds(ms).count(); }

// For the Welcome: the timeout is positive (the flag says so), and beyond 49 days it is
// as good as never.
std::uint32_t idle_timeout_ms(std::chrono::milliseconds timeout) {
  return static_cast<std::uint32_t>(std::clamp<std::int64_t>(timeout.count(), 0, std::numeric_limits<std::uint32_t>::max()));
}

std::string type_name(const protocol::Message& message) {
  return std::string(protocol::message_type_name(protocol::type_of(message)));
}

}  // namespace

Session::Session(asio::ip::tcp::socket socket, ServerContext& context, std::uint64_t id)
    : socket_(std::move(socket)), context_(context), id_(id) {
  boost::system::error_code ec;
  const auto endpoint = socket_.remote_endpoint(ec);
  peer_ = ec ? std::string("(unknown peer)") : endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
}

void Session::start() {
  ++context_.metrics.connections_open;
  spdlog::info("session {} opened from {}", id_, peer_);
  server_nonce_ = protocol::fresh_nonce();
  // Sync sends (send_now) must return would_block rather than wait.
  boost::system::error_code ec;
  socket_.non_blocking(true, ec);
  if (ec) return fail_later(ec, "making the socket non-blocking");
  handshake_deadline_ns_ = protocol::steady_now_ns() + ns(context_.options.handshake_timeout);
  send(0, protocol::Challenge{server_nonce_, context_.options.server_name});
  do_read();
}

// --- reading ------------------------------------------------------------------

void Session::do_read() {
  if (in_.size() < in_end_ + kReadChunk) in_.resize(in_end_ + kReadChunk);
  reading_ = true;
  read_since_ns_ = protocol::steady_now_ns();
  socket_.async_read_some(asio::buffer(in_.data() + in_end_, in_.size() - in_end_),
                          [self = shared_from_this()](const boost::system::error_code& ec, std::size_t bytes) {
                            self->on_read(ec, bytes);
                          });
}

void Session::on_read(const boost::system::error_code& ec, std::size_t bytes) {
  reading_ = false;
  if (state_ == State::Stopped) return;
  if (state_ == State::Closing) {
    // Only draining what the peer still sends, so that closing does not reset.
    if (ec) {
      stop(close_reason_);
    } else {
      in_end_ = 0;
      do_read();
    }
    return;
  }
  if (ec == asio::error::eof && state_ == State::Ready) {
    // The client is done sending; it still gets what is queued for it.
    begin_close("the client closed its side");
    return;
  }
  if (ec) {
    fail(ec, "read");
    return;
  }
  context_.metrics.bytes_in += bytes;
  last_read_ns_ = protocol::steady_now_ns();
  in_end_ += bytes;
  process_input();
}

void Session::process_input() {
  const protocol::DecodeLimits limits{context_.options.max_message_size};
  while (state_ == State::AwaitingHandshake || state_ == State::Ready) {
    if (replies_full()) {
      if (!input_paused_) context_.metrics.count_breach("reply_queue");
      input_paused_ = true;
      return;
    }
    const std::span<const std::byte> pending(in_.data() + in_begin_, in_end_ - in_begin_);
    auto result = protocol::decode(pending, limits);
    if (result.status == protocol::DecodeStatus::NeedMore) {
      // Keep the undecoded tail at the front; give back a buffer a big message grew.
      std::memmove(in_.data(), in_.data() + in_begin_, in_end_ - in_begin_);
      in_end_ -= in_begin_;
      in_begin_ = 0;
      if (in_end_ == 0 && in_.size() > 4 * kReadChunk) std::vector<std::byte>(kReadChunk).swap(in_);
      do_read();
      return;
    }
    if (result.status == protocol::DecodeStatus::Bad) {
      std::uint32_t request_id = 0;
      if (result.error.code != ErrorCode::BadMagic && pending.size() >= protocol::kHeaderSize) {
        protocol::ByteReader header(pending.subspan(8, 4));
        request_id = header.integer<std::uint32_t>("request id");
      }
      spdlog::warn("session {} ({}): bad frame: {}: {}", id_, who(), protocol::error_code_name(result.error.code),
                   result.error.message);
      close_with_error(request_id, result.error.code, result.error.message);
      return;
    }
    in_begin_ += result.consumed;
    handle(std::move(result.envelope));
  }
}

void Session::handle(protocol::Envelope&& envelope) {
  const std::uint32_t request_id = envelope.request_id;
  if (state_ == State::AwaitingHandshake) {
    if (const auto* handshake = std::get_if<protocol::Handshake>(&envelope.message)) {
      handle_handshake(request_id, *handshake);
    } else {
      close_with_error(request_id, ErrorCode::NotAuthenticated,
                       type_name(envelope.message) + " before the handshake");
    }
    return;
  }
  handle_request(request_id, envelope.message);
}

void Session::handle_handshake(std::uint32_t request_id, const protocol::Handshake& handshake) {
  client_name_ = handshake.client_name;
  role_ = handshake.role;
  std::string failure;
  // The proof is checked first, so only a holder of the token learns which roles exist.
  if (!context_.authenticator.verify(handshake, server_nonce_)) {
    failure = "the handshake proof does not match this server's token";
  } else if ((rights_ = context_.rights.find(handshake.role)) == nullptr) {
    failure = "role '" + handshake.role + "' is not known to this server";
  }
  if (!failure.empty()) {
    ++context_.metrics.auth_failures;
    spdlog::warn("session {} ({}): authentication failed: {}", id_, who(), failure);
    close_with_error(request_id, ErrorCode::AuthFailed, failure);
    return;
  }
  state_ = State::Ready;
  handshake_deadline_ns_ = 0;
  spdlog::info("session {} ({}) authenticated", id_, who());
  send(request_id,
       protocol::Welcome{id_, context_.authenticator.welcome_proof(handshake.client_nonce, server_nonce_),
                         idle_timeout_ms(context_.options.idle_timeout)});
}

void Session::handle_request(std::uint32_t request_id, protocol::Message& message) {
  using namespace protocol;
  if (auto* m = std::get_if<Allocate>(&message)) return on_allocate(request_id, *m);
  if (auto* m = std::get_if<Attach>(&message)) return on_attach(request_id, *m);
  if (std::holds_alternative<ListPools>(message)) return on_list_pools(request_id);
  if (auto* m = std::get_if<Subscribe>(&message)) return on_subscribe(request_id, *m);
  if (auto* m = std::get_if<Resume>(&message)) return on_resume(request_id, *m);
  if (auto* m = std::get_if<Unsubscribe>(&message)) return on_unsubscribe(request_id, *m);
  if (auto* m = std::get_if<WriteBatch>(&message)) return on_write_batch(request_id, *m);
  if (auto* m = std::get_if<BarrierArrive>(&message)) return on_barrier_arrive(request_id, *m);
  if (auto* m = std::get_if<ClockPing>(&message)) {
    // t2 is when the bytes arrived; t3 is stamped as the reply goes out.
    queue({nullptr, Envelope{request_id, ClockPong{m->t1, last_read_ns_, 0, protocol::this_clock_domain()}}});
    return;
  }
  if (std::holds_alternative<StatsRequest>(message)) return on_stats(request_id);
  if (std::holds_alternative<Bye>(message)) return begin_close("client said bye");
  if (std::holds_alternative<Handshake>(message)) {
    return send_error(request_id, ErrorCode::UnexpectedMessage, "the session is already authenticated");
  }
  send_error(request_id, ErrorCode::UnexpectedMessage, type_name(message) + " is not a request");
}

// --- requests -----------------------------------------------------------------

void Session::on_allocate(std::uint32_t request_id, const protocol::Allocate& request) {
  if (!rights_->can_allocate(request.name)) {
    return send_error(request_id, ErrorCode::PermissionDenied,
                      "role '" + role_ + "' may not allocate pool '" + request.name + "'");
  }
  const bool existed = context_.pools.find(request.name) != nullptr;
  if (!existed && context_.pools.owned_by(client_name_) >= context_.options.max_pools_per_client) {
    context_.metrics.count_breach("max_pools_per_client");
    const std::string message = "client '" + client_name_ + "' already allocated " +
                                std::to_string(context_.options.max_pools_per_client) +
                                " pools, the limit of --max-pools-per-client";
    spdlog::warn("session {} ({}): allocation of '{}' refused: {}", id_, who(), request.name, message);
    return send_error(request_id, ErrorCode::LimitExceeded, message);
  }
  auto result = context_.pools.allocate(request, client_name_);
  if (auto* error = std::get_if<protocol::Error>(&result)) {
    return send_error(request_id, error->code, std::move(error->message));
  }
  auto& info = std::get<protocol::PoolInfo>(result);
  if (!existed) {
    spdlog::info("session {} ({}) allocated pool '{}' (id {}): {} elements of {} bytes", id_, who(), info.name,
                 info.pool_id, info.element_count, info.element_size);
  }
  send(request_id, std::move(info));
}

void Session::on_attach(std::uint32_t request_id, const protocol::Attach& request) {
  if (!rights_->can_read(request.name)) {
    return send_error(request_id, ErrorCode::PermissionDenied,
                      "role '" + role_ + "' may not read pool '" + request.name + "'");
  }
  const pools::Pool* pool = context_.pools.find(request.name);
  if (pool == nullptr) {
    return send_error(request_id, ErrorCode::UnknownPool, "pool '" + request.name + "' does not exist");
  }
  send(request_id, pool->info());
}

void Session::on_list_pools(std::uint32_t request_id) {
  protocol::PoolList list;
  for (auto& info : context_.pools.list()) {
    if (rights_->can_read(info.name)) list.pools.push_back(std::move(info));
  }
  send(request_id, std::move(list));
}

const pools::Pool* Session::readable_pool(std::uint32_t request_id, std::uint32_t pool_id) {
  const pools::Pool* pool = context_.pools.find(pool_id);
  if (pool == nullptr) {
    send_error(request_id, ErrorCode::UnknownPool, "pool id " + std::to_string(pool_id) + " does not exist");
    return nullptr;
  }
  if (!rights_->can_read(pool->info().name)) {
    send_error(request_id, ErrorCode::PermissionDenied,
               "role '" + role_ + "' may not read pool '" + pool->info().name + "'");
    return nullptr;
  }
  return pool;
}

void Session::on_subscribe(std::uint32_t request_id, const protocol::Subscribe& request) {
  const pools::Pool* pool = readable_pool(request_id, request.pool_id);
  if (pool == nullptr) return;
  context_.pools.subscribe(request.pool_id, *this);
  // A fresh dirty set: the snapshot covers everything committed so far.
  dirty_.insert_or_assign(request.pool_id, pools::DirtySet(pool->element_count()));
  send(request_id, pool->snapshot());
}

void Session::on_resume(std::uint32_t request_id, const protocol::Resume& request) {
  const pools::Pool* pool = readable_pool(request_id, request.pool_id);
  if (pool == nullptr) return;
  auto resumed = *context_.pools.resume(request);
  const bool changes = resumed.mode == protocol::ResumeMode::Changes;
  ++(changes ? context_.metrics.resumes_changes : context_.metrics.resumes_snapshot);
  spdlog::debug("session {} ({}) resumed '{}' from version {} at {}: {}", id_, who(), pool->info().name,
                request.held_version, pool->version(), changes ? "changes only" : "full snapshot");
  context_.pools.subscribe(request.pool_id, *this);
  // As on subscribe: the reply covers everything committed so far.
  dirty_.insert_or_assign(request.pool_id, pools::DirtySet(pool->element_count()));
  send(request_id, std::move(resumed));
}

void Session::on_unsubscribe(std::uint32_t request_id, const protocol::Unsubscribe& request) {
  if (context_.pools.find(request.pool_id) == nullptr) {
    return send_error(request_id, ErrorCode::UnknownPool, "pool id " + std::to_string(request.pool_id) + " does not exist");
  }
  context_.pools.unsubscribe(request.pool_id, *this);
  dirty_.erase(request.pool_id);
  send(request_id, protocol::Ack{});
}

void Session::on_write_batch(std::uint32_t request_id, const protocol::WriteBatch& request) {
  const pools::Pool* pool = context_.pools.find(request.pool_id);
  if (pool == nullptr) {
    return send_error(request_id, ErrorCode::UnknownPool, "pool id " + std::to_string(request.pool_id) + " does not exist");
  }
  if (!rights_->can_write(pool->info().name)) {
    return send_error(request_id, ErrorCode::PermissionDenied,
                      "role '" + role_ + "' may not write pool '" + pool->info().name + "'");
  }
  auto result = context_.pools.commit(request, protocol::steady_now_ns());
  if (auto* error = std::get_if<protocol::Error>(&result)) {
    return send_error(request_id, error->code, std::move(error->message));
  }
  ++context_.metrics.commits;
  // The commit is journaled; acknowledge before fanning out, so the writer does not
  // wait for every subscriber's send. A writer subscribed to its own pool still gets
  // its update before the ack (on_commit does nothing if it is not subscribed).
  CommitUpdate update(*pool, request.ranges);
  on_commit(update);
  send(request_id, std::get<protocol::WriteAck>(result));
  // The subscribers' sends in one system call, after the ack's own.
  update.send_through(context_.fanout_sends);
  context_.pools.publish(update, this);
  context_.fanout_sends.flush();
}

void Session::on_stats(std::uint32_t request_id) {
  protocol::Stats stats;
  for (auto& sample : context_.metrics.samples()) stats.entries.push_back({std::move(sample.name), sample.value});
  send(request_id, std::move(stats));
}

void Session::on_barrier_arrive(std::uint32_t request_id, const protocol::BarrierArrive& request) {
  if (request.group.empty()) return send_error(request_id, ErrorCode::InvalidArgument, "barrier group is empty");
  if (request.expected == 0) {
    return send_error(request_id, ErrorCode::InvalidArgument,
                      "barrier '" + request.group + "' expects 0 members; it needs at least 1");
  }
  context_.barriers.arrive(id_, request);
}

void Session::send_barrier_release(const protocol::BarrierRelease& release) {
  if (state_ != State::Ready) return;
  // Pushed with request id 0, as docs/PROTOCOL.md says.
  send(0, release);
}

// --- writing ------------------------------------------------------------------

void Session::send(std::uint32_t request_id, protocol::Message message) {
  queue({std::make_shared<const protocol::Bytes>(protocol::encode(protocol::Envelope{request_id, std::move(message)})),
         std::nullopt});
}

void Session::send_error(std::uint32_t request_id, ErrorCode code, std::string message) {
  if (message.size() > kMaxErrorText) message.resize(kMaxErrorText);
  context_.metrics.count_error(code);
  spdlog::debug("session {} ({}): request {} failed: {}: {}", id_, who(), request_id, protocol::error_code_name(code),
                message);
  send(request_id, protocol::ErrorMessage{code, std::move(message)});
}

void Session::close_with_error(std::uint32_t request_id, ErrorCode code, std::string message) {
  std::string reason = std::string(protocol::error_code_name(code)) + ": " + message;
  send_error(request_id, code, std::move(message));
  begin_close(std::move(reason));
}

void Session::begin_close(std::string reason) {
  if (state_ == State::Closing || state_ == State::Stopped) return;
  state_ = State::Closing;
  close_reason_ = std::move(reason);
  handshake_deadline_ns_ = 0;
  context_.pools.unsubscribe_all(*this);
  dirty_.clear();
  if (!writing_) finish_close();
}

bool Session::replies_full() const {
  return replies_.size() >= kMaxQueuedReplies ||
         queued_bytes_ >= kMaxQueuedMessages * std::size_t{context_.options.max_message_size};
}

void Session::queue(Outgoing outgoing) {
  if (outgoing.frame) queued_bytes_ += outgoing.frame->size();
  replies_.push_back(std::move(outgoing));
  if (!writing_) do_write();
}

void Session::do_write() {
  writing_ = true;  // on_commit marks dirty sets while the loop below runs (no re-entry)
  while (SharedBytes frame = next_frame()) {
    if (!send_now(std::move(frame))) return;
  }
  writing_ = false;
  if (state_ == State::Closing) finish_close();
}

SharedBytes Session::next_frame() {
  if (replies_.empty()) return take_dirty_update();
  Outgoing next = std::move(replies_.front());
  replies_.pop_front();
  if (next.frame) queued_bytes_ -= next.frame->size();
  if (next.pong) {
    std::get<protocol::ClockPong>(next.pong->message).t3 = protocol::steady_now_ns();
    next.frame = std::make_shared<const protocol::Bytes>(protocol::encode(*next.pong));
  }
  return std::move(next.frame);
}

bool Session::send_now(SharedBytes frame) {
  writing_ = true;
  boost::system::error_code ec;
  std::size_t sent = socket_.send(asio::buffer(*frame), 0, ec);
  if (ec == asio::error::would_block || ec == asio::error::try_again) {
    ec = {};
    sent = 0;
  }
  return after_send(std::move(frame), sent, ec);
}

bool Session::after_send(SharedBytes frame, std::size_t sent, const boost::system::error_code& ec) {
  if (ec) {
    fail_later(ec, "write");
    return false;
  }
  context_.metrics.bytes_out += sent;
  if (sent == frame->size()) return true;
  // A short write: the rest waits for the socket, and later updates coalesce in the
  // dirty sets until it is out.
  start_async_write(std::move(frame), sent);
  return false;
}

void Session::start_async_write(SharedBytes frame, std::size_t offset) {
  write_since_ns_ = protocol::steady_now_ns();
  const auto buffer = asio::buffer(*frame) + offset;
  asio::async_write(socket_, buffer,
                    [self = shared_from_this(), frame = std::move(frame)](const boost::system::error_code& ec,
                                                                          std::size_t bytes) {
                      self->on_write(ec, bytes);
                    });
}

void Session::on_write(const boost::system::error_code& ec, std::size_t bytes) {
  write_since_ns_ = 0;
  if (state_ == State::Stopped) return;
  if (ec) {
    fail(ec, "write");
    return;
  }
  context_.metrics.bytes_out += bytes;
  do_write();
  if (input_paused_ && !replies_full()) {
    input_paused_ = false;
    process_input();
  }
}

void Session::on_commit(CommitUpdate& update) {
  if (state_ != State::Ready) return;
  const auto it = dirty_.find(update.pool().info().pool_id);
  if (it == dirty_.end()) return;
  if (writing_) {
    it->second.mark(update.ranges());
    return;
  }
  ++context_.metrics.updates_shared;
  if (SendBatch* batch = update.batch()) {
    // With the fan-out's other sends; sent() takes it from there.
    writing_ = true;
    batch->add(socket_.native_handle(), update.frame(), *this);
    return;
  }
  if (send_now(update.frame())) writing_ = false;
}

void Session::sent(SharedBytes frame, std::size_t bytes, int error) {
  if (state_ == State::Stopped) return;
  if (after_send(std::move(frame), bytes, boost::system::error_code(error, boost::system::system_category()))) {
    writing_ = false;
  }
}

SharedBytes Session::take_dirty_update() {
  if (dirty_.empty()) return nullptr;
  // Round robin from the pool after the last one sent, so one busy pool cannot starve another.
  auto it = dirty_.upper_bound(last_dirty_pool_);
  for (std::size_t n = 0; n < dirty_.size(); ++n, ++it) {
    if (it == dirty_.end()) it = dirty_.begin();
    if (it->second.empty()) continue;
    const pools::Pool* pool = context_.pools.find(it->first);
    last_dirty_pool_ = it->first;
    const auto commits = it->second.commits();
    if (commits > 1) {
      ++context_.metrics.updates_coalesced;
      context_.metrics.commits_coalesced += commits;
    }
    return std::make_shared<const protocol::Bytes>(
        protocol::encode(protocol::Envelope{0, it->second.take_update(*pool)}));
  }
  return nullptr;
}

void Session::finish_close() {
  if (lingering_) return;
  lingering_ = true;
  boost::system::error_code ec;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_send, ec);
  if (ec) {
    stop(close_reason_);
    return;
  }
  linger_deadline_ns_ = protocol::steady_now_ns() + ns(kLinger);
  if (!reading_) {
    in_end_ = 0;
    do_read();
  }
}

// --- deadlines and failures -----------------------------------------------------

void Session::check_timeouts(std::int64_t now_ns) {
  if (state_ == State::Stopped) return;
  if (linger_deadline_ns_ != 0 && now_ns >= linger_deadline_ns_) return on_linger_timeout();
  if (write_since_ns_ != 0 && now_ns - write_since_ns_ >= ns(context_.options.write_timeout)) {
    return on_write_timeout();
  }
  if (handshake_deadline_ns_ != 0 && now_ns >= handshake_deadline_ns_) return on_handshake_timeout();
  // A paused reader (reply queue full) is waiting for its own writes, not idle.
  if (state_ != State::Closing && reading_ && now_ns - read_since_ns_ >= ns(context_.options.idle_timeout)) {
    on_idle_timeout();
  }
}

void Session::on_handshake_timeout() {
  context_.metrics.count_breach("handshake_timeout_ms");
  spdlog::warn("session {} ({}): no handshake within {} ms", id_, who(), context_.options.handshake_timeout.count());
  close_with_error(0, ErrorCode::Timeout,
                   "no handshake within " + std::to_string(context_.options.handshake_timeout.count()) +
                       " ms (--handshake-timeout-ms)");
}

void Session::on_idle_timeout() {
  spdlog::info("session {} ({}): idle for {} ms", id_, who(), context_.options.idle_timeout.count());
  close_with_error(0, ErrorCode::Timeout,
                   "no bytes from the client for " + std::to_string(context_.options.idle_timeout.count()) + " ms");
}

void Session::on_write_timeout() {
  ++context_.metrics.slow_disconnects;
  context_.metrics.count_breach("write_timeout_ms");
  spdlog::warn("session {} ({}): slow subscriber disconnected: a write did not complete within {} ms", id_, who(),
               context_.options.write_timeout.count());
  stop("write timeout");
}

void Session::on_linger_timeout() { stop(close_reason_); }

void Session::fail(const boost::system::error_code& ec, std::string_view what) {
  if (ec == asio::error::eof || ec == asio::error::connection_reset || ec == asio::error::broken_pipe) {
    stop("peer closed the connection");
  } else {
    stop(std::string(what) + " failed: " + ec.message());
  }
}

void Session::fail_later(const boost::system::error_code& ec, std::string_view what) {
  writing_ = true;  // nothing more is sent; updates until then only mark dirty sets
  asio::post(socket_.get_executor(), [self = shared_from_this(), ec, what = std::string(what)] {
    if (self->state_ != State::Stopped) self->fail(ec, what);
  });
}

void Session::stop(std::string_view reason) {
  if (state_ == State::Stopped) return;
  const auto self = shared_from_this();  // the manager's reference goes below
  state_ = State::Stopped;
  boost::system::error_code ec;
  socket_.close(ec);
  context_.pools.unsubscribe_all(*this);
  dirty_.clear();
  replies_.clear();
  queued_bytes_ = 0;
  --context_.metrics.connections_open;
  spdlog::info("session {} ({}) closed: {}", id_, who(), reason);
  context_.barriers.remove_member(id_);
  context_.sessions.remove(id_);
}

std::string Session::who() const {
  return peer_ + (client_name_.empty() ? "" : " '" + client_name_ + "'") + (role_.empty() ? "" : " as " + role_);
}

}  // namespace aquapool::server
