#pragma once
// One TCP connection to aquapoold, and the one part of the TCP transport that touches
// a socket: it resolves the host, connects, writes frames from a queue (one write in
// flight at a time) and decodes the frames it reads. What the messages mean is its
// owner's business (client/tcp_transport.cpp).
//
// Reading is shared. The I/O thread reads whenever the socket is readable; a caller
// thread that waits for the reply to a request it sent itself may read in its place
// (lead_read), so that the reply wakes the caller directly instead of waking the I/O
// thread, which then wakes the caller. Whoever reads does so under one lock and
// decodes in the socket's order; frames the caller does not take go to on_message on
// the I/O thread, in that order, and the caller stops reading at the first of them.
//
// One object per connection attempt, kept alive by its own pending operations.
// Every failure goes through one sink, which closes the socket and reports once
// through on_failed, saying what failed: the host did not resolve, the connect
// failed, the server closed the connection or it broke, or the server sent a frame
// that does not decode. After close(), finish() or a failure no handler of this
// object runs again (except finish()'s `done`), so a dropped connection's late
// completions cannot reach the next one.
//
// Not thread-safe, but for send_now() and lead_read(): create it, call it and get its
// handlers on the io_context's one thread. Asio stays in client/tcp/ and client/tcp_transport.cpp; no header outside
// them includes this one.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "protocol/codec.hpp"
#include "protocol/error.hpp"

namespace aquapool::client::tcp {

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  struct Target {
    std::string host;
    std::uint16_t port = 0;
    std::uint32_t max_message_size = protocol::kDefaultMaxMessageSize;  // of a frame read
  };

  struct Handlers {
    std::function<void()> on_connected;  // TCP is up; the server speaks first
    std::function<void(protocol::Envelope&& envelope)> on_message;
    std::function<void(const protocol::Error& why)> on_failed;
  };

  Connection(boost::asio::io_context& io, Target target, Handlers handlers);
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Resolves, connects and starts reading.
  void start();
  // Queues a frame; dropped unless the connection is up.
  void send(const protocol::Envelope& envelope);
  // Any thread: sends an encoded frame at once, with one non-blocking send, when the
  // connection is up and no write is queued or in flight, so that a caller's request
  // does not wait for the I/O thread to wake. Whatever a short send leaves goes out
  // from the I/O thread, in order (`frame` is taken then). False when nothing was
  // sent: then the caller queues the request through the I/O thread instead (a failed
  // socket is found there).
  bool send_now(std::vector<std::byte>& frame);
  // Any thread but the I/O thread: reads the socket itself until `done()` holds, the
  // deadline passes, or a frame comes that `take` declines (those go to on_message on
  // the I/O thread, in order). `take` handles a frame on this thread and says whether
  // it did. Returns at once when another thread is reading, when the I/O thread holds
  // frames it has not handed on yet (the caller's reply may be one), or when the
  // connection cannot be read: then the I/O thread reads. A read failure found here is
  // reported by the I/O thread. Either way the caller then waits as it would have.
  using Take = std::function<bool(protocol::Envelope& envelope)>;
  void lead_read(const Take& take, const std::function<bool()>& done, std::chrono::steady_clock::time_point deadline);
  // Sends `last` after what is queued and then closes; `done` runs once the socket is
  // closed (at once when the connection is not up, also when the write fails).
  void finish(const protocol::Envelope& last, std::function<void()> done);
  // Closes now, without draining what is queued.
  void close();

  // "host:port", for messages.
  const std::string& peer() const { return peer_; }

 private:
  enum class State { Starting, Open, Finishing, Closed };
  enum class Step { Resolve, Connect, Read, Write };

  // I/O thread: waits for the socket to be readable, unless a wait is armed already.
  void wait_readable();
  void on_readable(const boost::system::error_code& ec);
  // I/O thread: hands the inbox to on_message until it stays empty, then waits again.
  // A caller that leaves frames or a failure behind posts it.
  void pump();
  // With read_mutex_ held: reads what the socket holds and decodes every complete
  // frame into the inbox. False once the connection cannot be read on (read_failure_
  // says why).
  bool read_locked();
  bool decode_locked();
  void do_write();  // with send_mutex_ held
  void on_write(const boost::system::error_code& ec);
  // The failure sink: closes and reports `why` once.
  void fail(const boost::system::error_code& ec, Step step);
  void fail(const protocol::Error& why);
  void close_socket();

  boost::asio::ip::tcp::socket socket_;
  boost::asio::ip::tcp::resolver resolver_;
  Target target_;
  std::string peer_;
  Handlers handlers_;
  State state_ = State::Starting;
  bool waiting_ = false;  // a wait for readability is armed (I/O thread only)
  std::vector<protocol::Envelope> delivering_;  // the inbox taken, being handed to on_message (I/O thread only)
  std::function<void()> finished_;

  // The read side, shared with lead_read()'s callers.
  std::mutex read_mutex_;
  bool readable_ = false;  // open: lead_read() may use the socket
  std::vector<std::byte> read_buffer_;
  std::size_t read_filled_ = 0;
  std::vector<protocol::Envelope> inbox_;  // decoded, for on_message
  bool delivering_now_ = false;            // the I/O thread is handing frames it took from the inbox on
  std::optional<protocol::Error> read_failure_;

  // The write side, shared with send_now()'s callers.
  std::mutex send_mutex_;
  bool sendable_ = false;  // open, and not finishing: send_now() may use the socket
  std::deque<std::vector<std::byte>> write_queue_;
  bool writing_ = false;
};

}  // namespace aquapool::client::tcp
