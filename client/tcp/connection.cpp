#include "client/tcp/connection.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <span>
#include <thread>
#include <utility>

namespace aquapool::client::tcp {

using protocol::ErrorCode;

Connection::Connection(EventLoop& loop, Target target, Handlers handlers)
    : loop_(loop),
      target_(std::move(target)),
      peer_(target_.host + ":" + std::to_string(target_.port)),
      handlers_(std::move(handlers)) {}

Connection::~Connection() {
  watch_.reset();
  if (connecting_fd_ >= 0) ::close(connecting_fd_);
  if (fd_ >= 0) ::close(fd_);
}

void Connection::start() {
  // An address needs no lookup, and no thread; it is handled on the next turn all the
  // same, so that start() never reports a failure from inside the owner's call.
  auto numeric = resolve(target_.host, target_.port, AI_NUMERICHOST);
  if (!numeric.endpoints.empty()) {
    loop_.post([self = shared_from_this(), numeric = std::move(numeric)]() mutable {
      self->on_resolved(std::move(numeric));
    });
    return;
  }
  // A name may take the resolver seconds: on a thread of its own, which holds neither
  // this object (it may be closed and gone by then) nor the loop (nor that).
  try {
    std::thread([host = target_.host, port = target_.port, weak = weak_from_this(), inbox = loop_.inbox()] {
      auto resolved = std::make_shared<Resolved>(resolve(host, port, AI_ADDRCONFIG));
      inbox->post([weak, resolved] {
        if (const auto self = weak.lock()) self->on_resolved(std::move(*resolved));
      });
    }).detach();
  } catch (const std::system_error& e) {
    loop_.post([self = shared_from_this(), why = std::string(e.what())] { self->fail(Step::Resolve, why); });
  }
}

Connection::Resolved Connection::resolve(const std::string& host, std::uint16_t port, int flags) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = flags | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const int status = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  Resolved resolved;
  if (status != 0) {
    resolved.error = status == EAI_SYSTEM ? std::strerror(errno) : ::gai_strerror(status);
    return resolved;
  }
  for (const auto* at = found; at != nullptr; at = at->ai_next) {
    if (at->ai_addrlen > sizeof(sockaddr_storage)) continue;
    Endpoint endpoint;
    std::memcpy(&endpoint.address, at->ai_addr, at->ai_addrlen);
    endpoint.length = at->ai_addrlen;
    endpoint.family = at->ai_family;
    resolved.endpoints.push_back(endpoint);
  }
  ::freeaddrinfo(found);
  return resolved;
}

void Connection::on_resolved(Resolved resolved) {
  if (state_ != State::Starting) return;
  if (resolved.endpoints.empty()) return fail(Step::Resolve, resolved.error);
  endpoints_ = std::move(resolved.endpoints);
  connect_next();
}

void Connection::connect_next() {
  while (next_endpoint_ < endpoints_.size()) {
    const auto& endpoint = endpoints_[next_endpoint_++];
    const int socket = ::socket(endpoint.family, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (socket < 0) {
      last_connect_error_ = std::strerror(errno);
      continue;
    }
    if (::connect(socket, reinterpret_cast<const sockaddr*>(&endpoint.address), endpoint.length) != 0 &&
        errno != EINPROGRESS) {
      last_connect_error_ = std::strerror(errno);
      ::close(socket);
      continue;
    }
    // Connected or on its way: the socket says which once it is writable.
    try {
      watch_.emplace(loop_, socket, EPOLLOUT, [this](std::uint32_t events) { on_events(events); });
    } catch (const std::system_error& e) {
      ::close(socket);
      return fail(Step::Connect, e.what());
    }
    connecting_fd_ = socket;
    return;
  }
  fail(Step::Connect, last_connect_error_);
}

void Connection::on_events(std::uint32_t) {
  // Kept alive through the handlers it calls, which may drop the owner's reference.
  const auto self = shared_from_this();
  if (state_ == State::Starting) return on_connect_done();
  on_ready();
}

void Connection::on_connect_done() {
  int error = 0;
  socklen_t length = sizeof error;
  if (::getsockopt(connecting_fd_, SOL_SOCKET, SO_ERROR, &error, &length) != 0) error = errno;
  if (error != 0) {
    watch_.reset();
    ::close(std::exchange(connecting_fd_, -1));
    last_connect_error_ = std::strerror(error);
    return connect_next();
  }
  if (!take_socket(std::exchange(connecting_fd_, -1))) return;
  state_ = State::Open;
  handlers_.on_connected();
}

bool Connection::take_socket(int socket) {
  const int one = 1;
  ::setsockopt(socket, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // a latency hint; the connection works without
  // A caller waiting for its reply blocks in recv (one call, where poll and recv were
  // two); every other read and send says MSG_DONTWAIT. The receive timeout lets a
  // blocked caller look at its deadline now and then. Without either, a caller would
  // spin on recv or sleep past its deadline: the connection fails instead.
  const timeval slice{0, static_cast<suseconds_t>(kReplyWaitSlice.count())};
  const auto flags = ::fcntl(socket, F_GETFL);
  if (flags < 0 || ::fcntl(socket, F_SETFL, flags & ~O_NONBLOCK) != 0 ||
      ::setsockopt(socket, SOL_SOCKET, SO_RCVTIMEO, &slice, sizeof slice) != 0) {
    const auto why = std::string(std::strerror(errno));
    watch_.reset();
    ::close(socket);
    fail({ErrorCode::Unreachable, "cannot set up the connection to " + peer_ + ": " + why});
    return false;
  }
  std::scoped_lock lock(read_mutex_, send_mutex_, interest_mutex_);
  fd_ = socket;
  interest_ = EPOLLOUT;  // what the watch has while connecting
  readable_ = true;
  sendable_ = true;
  update_interest_locked();  // reads and the end of the stream, unless the owner said it expects nothing
  return true;
}

void Connection::update_interest_locked() {
  // While a caller reads, data may not wake the I/O thread: it would find the read
  // lock taken, and the set would report the same socket on every wait until the
  // caller is done. The end of the stream stays watched for (so that a call does not
  // turn it off and on): the caller that holds the lock sees it at once too, and lets
  // go. Once finishing, nothing is read.
  const bool reads = !reads_ended_ && !caller_reading_ && (owner_reads_ || pending_replies_ > 0);
  const std::uint32_t wanted =
      (reads_ended_ ? 0u : EPOLLRDHUP) | (reads ? EPOLLIN : 0u) | (write_held_up_ ? EPOLLOUT : 0u);
  if (wanted == interest_ || fd_ < 0) return;
  interest_ = wanted;
  watch_->want(wanted);
}

void Connection::set_write_interest(bool on) {
  std::lock_guard lock(interest_mutex_);
  write_held_up_ = on;
  update_interest_locked();
}

void Connection::want_reads(bool wanted) {
  std::lock_guard lock(interest_mutex_);
  owner_reads_ = wanted;
  update_interest_locked();
}

void Connection::reply_settled() {
  std::lock_guard lock(interest_mutex_);
  if (pending_replies_ > 0) --pending_replies_;
  update_interest_locked();
}

void Connection::send(const protocol::Envelope& envelope) {
  if (state_ != State::Open) return;
  {
    std::lock_guard lock(send_mutex_);
    const bool idle = write_queue_.empty();
    protocol::encode(envelope, write_queue_.emplace_back());
    if (!idle) return;  // behind frames already on their way: a flush posted, or a write the set waits for
  }
  // Sent from the I/O thread's next turn, not from inside the caller's: a failure
  // then reaches on_failed outside whatever the owner was doing when it sent.
  loop_.post([self = shared_from_this()] { self->write_queued(); });
}

bool Connection::send_now(std::vector<std::byte>& frame) {
  std::lock_guard lock(send_mutex_);
  if (!sendable_ || !write_queue_.empty()) return false;
  const auto sent = ::send(fd_, frame.data(), frame.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  if (sent <= 0) return false;
  if (static_cast<std::size_t>(sent) == frame.size()) {
    last_sent_ = std::chrono::steady_clock::now().time_since_epoch().count();
    return true;
  }
  // A short send: the rest goes next, from the I/O thread once the socket takes more;
  // until then the queue keeps every other frame behind it.
  write_queue_.push_back(std::move(frame));
  write_offset_ = static_cast<std::size_t>(sent);
  set_write_interest(true);
  return true;
}

void Connection::finish(const protocol::Envelope& last, std::function<void()> done) {
  if (state_ != State::Open) {
    close();
    done();
    return;
  }
  state_ = State::Finishing;
  finished_ = std::move(done);
  {
    std::lock_guard lock(send_mutex_);
    sendable_ = false;  // so no caller sends, nor reads, from now on
    protocol::encode(last, write_queue_.emplace_back());
  }
  {
    // Nothing is read while finishing, so the set must not wake for reads either, not
    // even when a caller that was reading turns them back on.
    std::lock_guard lock(interest_mutex_);
    reads_ended_ = true;
    update_interest_locked();
  }
  write_queued();
}

void Connection::close() {
  state_ = State::Closed;
  close_socket();
}

Connection::Call Connection::call_now(std::vector<std::byte>& frame, const Take& take,
                                     const std::function<bool()>& done,
                                     std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(read_mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !readable_ || !handed_over()) {
    if (lock.owns_lock()) lock.unlock();
    // Another reader has the socket: the reply comes through it, or through the I/O
    // thread, which must then be reading.
    if (!send_now(frame)) return Call::NotSent;
    std::lock_guard interest(interest_mutex_);
    ++pending_replies_;
    update_interest_locked();
    return Call::Pending;
  }
  {
    // Before the send, so that the reply cannot wake the I/O thread as well.
    std::lock_guard interest(interest_mutex_);
    caller_reading_ = true;
    update_interest_locked();
  }
  const bool sent = send_now(frame);
  if (sent) read_own_reply(take, done, deadline);
  const bool answered = sent && done();
  {
    std::lock_guard interest(interest_mutex_);
    caller_reading_ = false;
    if (sent && !answered) ++pending_replies_;
    update_interest_locked();
  }
  lock.unlock();
  // What this caller leaves in the inbox, and a read failure, are the I/O thread's to
  // deliver and report; the socket may have nothing left to wake it for them.
  if (!handed_over()) loop_.post([self = shared_from_this()] { self->pump(); });
  return !sent ? Call::NotSent : answered ? Call::Answered : Call::Pending;
}

bool Connection::handed_over() {
  // Frames the I/O thread has read but not yet handed on may hold a caller's reply:
  // then the caller waits for it as it would have, or it would sleep in recv while
  // the I/O thread sets the reply beside it.
  std::lock_guard lock(inbox_mutex_);
  return inbox_.empty() && !read_failure_ && !delivering_now_;
}

void Connection::read_own_reply(const Take& take, const std::function<bool()>& done,
                                std::chrono::steady_clock::time_point deadline) {
  while (handed_over() && !done()) {
    if (std::chrono::steady_clock::now() >= deadline) return;
    if (!read_locked(Read::WaitForData)) return;
    // The caller's own frames, and any other it can handle here; the rest stay queued
    // for the I/O thread, in order.
    std::lock_guard inbox_lock(inbox_mutex_);
    std::erase_if(inbox_, [&take](protocol::Envelope& envelope) { return take(envelope); });
  }
}

void Connection::on_ready() {
  if (state_ != State::Open && state_ != State::Finishing) return;
  write_queued();
  if (state_ != State::Open) return;  // finishing: only the queue is left to send
  {
    // Held for a moment by a caller deciding whether to read, or for as long as its
    // reply takes by one that reads: this thread does not wait for either. What woke
    // it is then read by that caller, or wakes this thread's next wait again, as the
    // set reports a socket that still holds data on every wait.
    std::unique_lock lock(read_mutex_, std::try_to_lock);
    if (lock.owns_lock() && !read_failure_) read_locked(Read::Available);  // open (state_), so readable_ holds
  }
  pump();
}

void Connection::pump() {
  while (state_ == State::Open) {
    std::optional<protocol::Error> failure;
    {
      std::lock_guard lock(inbox_mutex_);
      delivering_now_ = false;
      if (inbox_.empty() && !read_failure_) return;
      delivering_.swap(inbox_);
      delivering_now_ = !delivering_.empty();
      failure = read_failure_;
    }
    for (auto& envelope : delivering_) {
      handlers_.on_message(std::move(envelope));
      if (state_ != State::Open) break;
    }
    // Cleared, not freed: the two vectors trade their storage from frame to frame.
    delivering_.clear();
    if (failure) return fail(*failure);
  }
}

bool Connection::read_locked(Read how) {
  static constexpr std::size_t kReadChunk = 64 * 1024;
  // Only the first recv may wait: what follows takes what the socket holds already.
  int flags = how == Read::WaitForData ? 0 : MSG_DONTWAIT;
  while (true) {
    if (read_buffer_.size() < read_filled_ + kReadChunk) read_buffer_.resize(read_filled_ + kReadChunk);
    const auto room = read_buffer_.size() - read_filled_;
    const auto got = ::recv(fd_, read_buffer_.data() + read_filled_, room, flags);
    flags = MSG_DONTWAIT;
    if (got > 0) {
      read_filled_ += static_cast<std::size_t>(got);
      if (!decode_locked()) return false;
      // A full buffer may have left more behind; a short read took what there was.
      if (static_cast<std::size_t>(got) < room) return true;
      continue;
    }
    // Another reader took it, or a waiting caller's slice passed.
    if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
    if (got < 0 && errno == EINTR) continue;
    auto why = got == 0 ? protocol::Error{ErrorCode::ConnectionClosed, "the server closed the connection"}
                        : protocol::Error{ErrorCode::ConnectionClosed,
                                          std::string("read failed: ") + std::strerror(errno)};
    std::lock_guard lock(inbox_mutex_);
    read_failure_ = std::move(why);
    return false;
  }
}

bool Connection::decode_locked() {
  std::size_t offset = 0;
  const protocol::DecodeLimits limits{target_.max_message_size};
  std::lock_guard lock(inbox_mutex_);
  while (true) {
    auto result = protocol::decode(std::span(read_buffer_.data() + offset, read_filled_ - offset), limits);
    if (result.status == protocol::DecodeStatus::NeedMore) break;
    if (result.status == protocol::DecodeStatus::Bad) {
      read_failure_ = protocol::Error{result.error.code, "the server sent a bad frame: " + result.error.message};
      return false;
    }
    offset += result.consumed;
    inbox_.push_back(std::move(result.envelope));
  }
  std::copy(read_buffer_.begin() + static_cast<std::ptrdiff_t>(offset),
            read_buffer_.begin() + static_cast<std::ptrdiff_t>(read_filled_), read_buffer_.begin());
  read_filled_ -= offset;
  return true;
}

void Connection::write_queued() {
  if (state_ != State::Open && state_ != State::Finishing) return;
  int error = 0;
  bool sent_all = false;
  {
    std::lock_guard lock(send_mutex_);
    error = flush_locked();
    sent_all = write_queue_.empty();
  }
  if (error != 0) return fail(Step::Write, std::strerror(error));
  if (state_ == State::Finishing && sent_all) {
    // Everything up to the last frame is written: close, and say so.
    close();
    if (finished_) std::exchange(finished_, nullptr)();
  }
}

int Connection::flush_locked() {
  while (!write_queue_.empty()) {
    const auto& front = write_queue_.front();
    const auto sent =
        ::send(fd_, front.data() + write_offset_, front.size() - write_offset_, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      set_write_interest(true);  // the set wakes the I/O thread once the socket takes more
      return 0;
    }
    if (sent < 0) return errno;
    write_offset_ += static_cast<std::size_t>(sent);
    if (write_offset_ == front.size()) {
      write_queue_.pop_front();
      write_offset_ = 0;
      last_sent_ = std::chrono::steady_clock::now().time_since_epoch().count();
    }
  }
  set_write_interest(false);
  return 0;
}

void Connection::fail(Step step, const std::string& detail) {
  switch (step) {
    case Step::Resolve:
      return fail({ErrorCode::HostNotFound, "cannot resolve host '" + target_.host + "' (port " +
                                                std::to_string(target_.port) + "): " + detail});
    case Step::Connect: return fail({ErrorCode::Unreachable, "cannot connect to " + peer_ + ": " + detail});
    case Step::Write: return fail({ErrorCode::ConnectionClosed, "write failed: " + detail});
  }
}

void Connection::fail(const protocol::Error& why) {
  if (state_ == State::Finishing) {
    // What was left unsent cannot go: the connection closes as finish() promised.
    close();
    if (finished_) std::exchange(finished_, nullptr)();
    return;
  }
  if (state_ != State::Starting && state_ != State::Open) return;
  close();
  handlers_.on_failed(why);
}

void Connection::close_socket() {
  // The shutdown first, outside the locks: it ends the wait of a caller reading in
  // call_now(), which then lets go of the read lock. fd_ changes on this thread only.
  if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
  // Under the locks: a caller in call_now() must not use a closed (or reused) fd, nor
  // change the interest of a watch that is gone.
  std::scoped_lock lock(read_mutex_, send_mutex_, interest_mutex_);
  readable_ = false;
  sendable_ = false;
  watch_.reset();  // out of the set before its descriptor closes
  if (connecting_fd_ >= 0) ::close(std::exchange(connecting_fd_, -1));
  if (fd_ >= 0) ::close(std::exchange(fd_, -1));
}

}  // namespace aquapool::client::tcp
