#include "client/tcp/connection.hpp"

#include <algorithm>
#include <sys/socket.h>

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
                                std::lock_guard lock(self->send_mutex_);
                                self->sendable_ = true;
                              }
                              self->do_read();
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

void Connection::do_read() {
  static constexpr std::size_t kReadChunk = 64 * 1024;
  if (read_buffer_.size() < read_filled_ + kReadChunk) read_buffer_.resize(read_filled_ + kReadChunk);
  socket_.async_read_some(asio::buffer(read_buffer_.data() + read_filled_, read_buffer_.size() - read_filled_),
                          [self = shared_from_this()](const boost::system::error_code& ec, std::size_t bytes) {
                            self->on_read(ec, bytes);
                          });
}

void Connection::on_read(const boost::system::error_code& ec, std::size_t bytes) {
  if (state_ != State::Open) return;
  if (ec) return fail(ec, Step::Read);
  read_filled_ += bytes;
  if (drain_frames()) do_read();
}

bool Connection::drain_frames() {
  std::size_t offset = 0;
  const protocol::DecodeLimits limits{target_.max_message_size};
  while (true) {
    auto result = protocol::decode(std::span(read_buffer_.data() + offset, read_filled_ - offset), limits);
    if (result.status == protocol::DecodeStatus::NeedMore) break;
    if (result.status == protocol::DecodeStatus::Bad) {
      fail({result.error.code, "the server sent a bad frame: " + result.error.message});
      return false;
    }
    offset += result.consumed;
    handlers_.on_message(std::move(result.envelope));
    if (state_ != State::Open) return false;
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
      if (ec == asio::error::eof) return fail({ErrorCode::ConnectionClosed, "the server closed the connection"});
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
  // Under the lock: a caller in send_now() must not send to a closed (or reused) fd.
  std::lock_guard lock(send_mutex_);
  sendable_ = false;
  boost::system::error_code ignored;
  socket_.shutdown(tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
}

}  // namespace aquapool::client::tcp
