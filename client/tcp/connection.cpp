#include "client/tcp/connection.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <boost/asio/connect.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>
#include <span>
#include <utility>

namespace aquapool::client::tcp {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using protocol::ErrorCode;

Connection::Connection(asio::io_context& io, Target target, Handlers handlers)
    : socket_(io),
      resolver_(io),
      target_(std::move(target)),
      peer_(target_.host + ":" + std::to_string(target_.port)),
      handlers_(std::move(handlers)) {}

void Connection::start() {
  resolver_.async_resolve(
      target_.host, std::to_string(target_.port),
      [self = shared_from_this()](const boost::system::error_code& ec, const tcp::resolver::results_type& results) {
        if (self->state_ != State::Starting) return;
        if (ec) return self->fail(ec, Step::Resolve);
        asio::async_connect(self->socket_, results,
                            [self](const boost::system::error_code& error, const tcp::endpoint&) {
                              if (self->state_ != State::Starting) return;
                              if (error) return self->fail(error, Step::Connect);
                              boost::system::error_code ignored;
                              self->socket_.set_option(tcp::no_delay(true), ignored);
                              self->state_ = State::Open;
                              {
                                std::scoped_lock lock(self->read_mutex_, self->send_mutex_);
                                self->readable_ = true;
                                self->sendable_ = true;
                              }
                              self->wait_readable();
                              self->handlers_.on_connected();
                            });
      });
}

void Connection::send(const protocol::Envelope& envelope) {
  if (state_ != State::Open) return;
  std::lock_guard lock(send_mutex_);
  protocol::encode(envelope, write_queue_.emplace_back());
  if (!writing_) do_write();
}

bool Connection::send_now(std::vector<std::byte>& frame) {
  std::lock_guard lock(send_mutex_);
  if (!sendable_ || writing_) return false;
  const auto sent = ::send(socket_.native_handle(), frame.data(), frame.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  if (sent <= 0) return false;
  if (static_cast<std::size_t>(sent) == frame.size()) return true;
  // A short send: the rest goes next, from the I/O thread; until then writing_ keeps
  // every other frame behind it.
  frame.erase(frame.begin(), frame.begin() + sent);
  write_queue_.push_back(std::move(frame));
  writing_ = true;
  asio::post(socket_.get_executor(), [self = shared_from_this()] {
    if (self->state_ == State::Closed) return;
    std::lock_guard relock(self->send_mutex_);
    self->do_write();
  });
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
  std::lock_guard lock(send_mutex_);
  sendable_ = false;
  protocol::encode(last, write_queue_.emplace_back());
  if (!writing_) do_write();
}

void Connection::close() {
  state_ = State::Closed;
  close_socket();
}

void Connection::lead_read(const Take& take, const std::function<bool()>& done,
                           std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(read_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  // Frames the I/O thread has read but not yet handed on may hold this caller's reply:
  // then the caller waits for it as it would have, or it would sleep in ppoll while
  // the I/O thread sets the reply beside it.
  const auto handed_over = [this] { return !readable_ || read_failure_ || !inbox_.empty() || delivering_now_; };
  while (!handed_over() && !done()) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) return;
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(left);
    const timespec wait{static_cast<time_t>(seconds.count()),
                        static_cast<long>(std::chrono::nanoseconds(left - seconds).count())};
    pollfd readable{socket_.native_handle(), POLLIN, 0};
    if (::ppoll(&readable, 1, &wait, nullptr) <= 0) continue;  // the deadline, or a signal
    if (!read_locked()) break;
    // The caller's own frames, and any other it can handle here; the rest stay queued
    // for the I/O thread, in order.
    std::erase_if(inbox_, [&take](protocol::Envelope& envelope) { return take(envelope); });
  }
  // What this caller leaves in the inbox, and a read failure, are the I/O thread's to
  // deliver and report. Its wait may not fire for them: epoll checks the socket again
  // when it hands an event over, and drops the event when this caller has emptied the
  // socket first.
  if (read_failure_ || !inbox_.empty()) {
    asio::post(socket_.get_executor(), [self = shared_from_this()] { self->pump(); });
  }
}

void Connection::wait_readable() {
  if (waiting_) return;
  waiting_ = true;
  socket_.async_wait(tcp::socket::wait_read,
                     [self = shared_from_this()](const boost::system::error_code& ec) { self->on_readable(ec); });
}

void Connection::on_readable(const boost::system::error_code& ec) {
  waiting_ = false;
  if (state_ != State::Open) return;
  if (ec) return fail(ec, Step::Read);
  {
    std::lock_guard lock(read_mutex_);
    if (!read_failure_) read_locked();  // open (state_), so readable_ holds
  }
  pump();
}

void Connection::pump() {
  while (state_ == State::Open) {
    std::optional<protocol::Error> failure;
    {
      std::lock_guard lock(read_mutex_);
      delivering_now_ = false;
      if (inbox_.empty() && !read_failure_) return wait_readable();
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

bool Connection::read_locked() {
  static constexpr std::size_t kReadChunk = 64 * 1024;
  while (true) {
    if (read_buffer_.size() < read_filled_ + kReadChunk) read_buffer_.resize(read_filled_ + kReadChunk);
    const auto room = read_buffer_.size() - read_filled_;
    const auto got = ::recv(socket_.native_handle(), read_buffer_.data() + read_filled_, room, MSG_DONTWAIT);
    if (got > 0) {
      read_filled_ += static_cast<std::size_t>(got);
      if (!decode_locked()) return false;
      // A full buffer may have left more behind; a short read took what there was.
      if (static_cast<std::size_t>(got) < room) return true;
      continue;
    }
    if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;  // another reader took it
    if (got < 0 && errno == EINTR) continue;
    read_failure_ = got == 0 ? protocol::Error{ErrorCode::ConnectionClosed, "the server closed the connection"}
                             : protocol::Error{ErrorCode::ConnectionClosed,
                                               std::string("read failed: ") + std::strerror(errno)};
    return false;
  }
}

bool Connection::decode_locked() {
  std::size_t offset = 0;
  const protocol::DecodeLimits limits{target_.max_message_size};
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

void Connection::do_write() {
  writing_ = true;
  asio::async_write(socket_, asio::buffer(write_queue_.front()),
                    [self = shared_from_this()](const boost::system::error_code& ec, std::size_t) {
                      self->on_write(ec);
                    });
}

void Connection::on_write(const boost::system::error_code& ec) {
  if (state_ == State::Closed) return;
  if (ec && state_ == State::Open) return fail(ec, Step::Write);
  {
    std::lock_guard lock(send_mutex_);
    writing_ = false;
    write_queue_.pop_front();
    if (!ec && !write_queue_.empty()) return do_write();
  }
  if (state_ == State::Finishing) {
    // Everything up to the last frame is written (or cannot be): close, and say so.
    close();
    if (finished_) std::exchange(finished_, nullptr)();
  }
}

void Connection::fail(const boost::system::error_code& ec, Step step) {
  switch (step) {
    case Step::Resolve:
      return fail({ErrorCode::HostNotFound, "cannot resolve host '" + target_.host + "' (port " +
                                                std::to_string(target_.port) + "): " + ec.message()});
    case Step::Connect:
      return fail({ErrorCode::Unreachable, "cannot connect to " + peer_ + ": " + ec.message()});
    case Step::Read:
      // The wait's own error; an end of stream is found by the read (read_locked).
      return fail({ErrorCode::ConnectionClosed, "read failed: " + ec.message()});
    case Step::Write:
      return fail({ErrorCode::ConnectionClosed, "write failed: " + ec.message()});
  }
}

void Connection::fail(const protocol::Error& why) {
  if (state_ != State::Starting && state_ != State::Open) return;
  close();
  handlers_.on_failed(why);
}

void Connection::close_socket() {
  resolver_.cancel();
  boost::system::error_code ignored;
  // The shutdown first, outside the locks: it ends the wait of a caller reading in
  // lead_read(), which then lets go of the read lock.
  socket_.shutdown(tcp::socket::shutdown_both, ignored);
  // Under both locks: a caller in send_now() or lead_read() must not use a closed (or
  // reused) fd.
  std::scoped_lock lock(read_mutex_, send_mutex_);
  readable_ = false;
  sendable_ = false;
  socket_.close(ignored);
}

}  // namespace aquapool::client::tcp
