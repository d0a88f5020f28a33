#pragma once
// One TCP connection to aquapoold, and the one part of the TCP transport that touches
// a socket: it resolves the host, connects, writes frames in order (a queue behind
// the first the socket does not take whole) and decodes the frames it reads. What the messages mean is its
// owner's business (client/tcp_transport.cpp).
//
// The socket sits in the I/O thread's epoll set (client/tcp/event_loop.hpp) with the
// events this object asks for, level-triggered, and they change only when what it
// expects changes: an update costs the I/O thread one epoll_wait and one recv. That is
// also what lets a caller keep the reply to its own request from waking the I/O
// thread: there is no read interest while a caller reads the socket itself (call_now),
// so that the reply wakes the caller alone, and the I/O thread sleeps on. Writes are
// watched for only while a write is held up.
//
// Reads are wanted only while a frame is expected that no caller reads: the owner
// says when it expects frames (want_reads: a handshake, a request of its own, a
// subscription), and a caller's reply left to the I/O thread counts until the caller
// has it (reply_settled). A connection that only writes is then read by its callers
// alone, and the interest needs no turning off and on around each call (two epoll_ctl
// calls). The end of the stream is always watched for, so that a closing server is
// seen all the same.
//
// Reading is shared. The I/O thread reads whenever the set says the socket is
// readable; a caller thread that waits for the reply to a request it sent itself may
// read in its place. Whoever reads does so under one lock and decodes in the socket's
// order; frames the caller does not take go to on_message on the I/O thread, in that
// order, and the caller stops reading at the first of them.
//
// Writing: a frame goes out with one non-blocking send, from the I/O thread (send) or
// a caller (call_now), when nothing is queued before it; what the socket does not take
// waits in the queue until the set says the socket takes more.
//
// One object per connection attempt. A host name is resolved on a thread of its own
// (getaddrinfo blocks); an address needs none. Every failure goes through one sink,
// which closes the socket and reports once through on_failed, saying what failed: the
// host did not resolve, the connect failed, the server closed the connection or it
// broke, or the server sent a frame that does not decode. After close(), finish() or a
// failure no handler of this object runs again (except finish()'s `done`), so a dropped
// connection's late completions cannot reach the next one.
//
// Not thread-safe, but for call_now() and reply_settled(): create it, call it, close it
// and get its handlers on the loop's thread.

#include <sys/socket.h>

#include <atomic>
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

#include "client/tcp/event_loop.hpp"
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

  Connection(EventLoop& loop, Target target, Handlers handlers);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Resolves, connects and starts reading.
  void start();
  // Queues a frame; dropped unless the connection is up.
  void send(const protocol::Envelope& envelope);
  // Any thread but the I/O thread: the direct way for a request whose reply the caller
  // waits for. Sends the encoded `frame` at once, with one non-blocking send, when the
  // connection is up and nothing is queued, so that the request does not wait for the
  // I/O thread to wake; what a short send leaves goes out from the I/O thread, in order
  // (`frame` is taken then). False when nothing was sent: then the caller queues the
  // request through the I/O thread instead (a failed socket is found there).
  //
  // Once sent, the caller reads the socket itself until `done()` holds, the deadline
  // passes, or a frame comes that `take` declines (those go to on_message on the I/O
  // thread, in order). `take` handles a frame on this thread and says whether it did.
  // It does not read when another thread is reading, when the I/O thread holds frames
  // it has not handed on yet (the caller's reply may be one), or when the connection
  // cannot be read: then the I/O thread reads. A read failure found here is reported by
  // the I/O thread. Either way the caller then waits as it would have.
  //
  // Pending: sent, and the reply is still to come through another reader; the set
  // reads for it until the caller calls reply_settled().
  enum class Call { NotSent, Answered, Pending };
  using Take = std::function<bool(protocol::Envelope& envelope)>;
  Call call_now(std::vector<std::byte>& frame, const Take& take, const std::function<bool()>& done,
                std::chrono::steady_clock::time_point deadline);
  // Any thread: the reply of a Pending call is in (or no longer awaited).
  void reply_settled();
  // I/O thread: whether the owner expects frames that no caller reads (at first it does:
  // the handshake).
  void want_reads(bool wanted);
  // Sends `last` after what is queued and then closes; `done` runs once the socket is
  // closed (at once when the connection is not up, also when the write fails).
  void finish(const protocol::Envelope& last, std::function<void()> done);
  // Closes now, without draining what is queued.
  void close();

  // "host:port", for messages.
  const std::string& peer() const { return peer_; }
  // When a frame last went out whole (steady clock); the epoch before the first.
  std::chrono::steady_clock::time_point last_sent() const {
    return std::chrono::steady_clock::time_point(std::chrono::steady_clock::duration(last_sent_.load()));
  }

 private:
  // How long a caller blocks in one recv before it looks at its deadline again.
  static constexpr std::chrono::microseconds kReplyWaitSlice{50'000};

  enum class State { Starting, Open, Finishing, Closed };
  enum class Step { Resolve, Connect, Write };
  // Where the host name led: the addresses to try in turn, or why there are none.
  struct Endpoint {
    sockaddr_storage address{};
    socklen_t length = 0;
    int family = 0;
  };
  struct Resolved {
    std::vector<Endpoint> endpoints;
    std::string error;
  };
  static Resolved resolve(const std::string& host, std::uint16_t port, int flags);

  void on_resolved(Resolved resolved);
  // Starts connecting to the next address; fails with the last error once none is left.
  void connect_next();
  void on_events(std::uint32_t events);
  // The connecting socket said it is writable: connected, or refused.
  void on_connect_done();
  // On connect: the socket becomes fd_, for reading and writing. False (and failed)
  // when it cannot be set up.
  bool take_socket(int socket);
  // Any thread, with interest_mutex_ held: gives the watch the events the flags below
  // call for (a no-op once closed, or when they are set already).
  void update_interest_locked();
  void set_write_interest(bool on);
  bool send_now(std::vector<std::byte>& frame);
  // Whether the I/O thread has handed on all it read (and no read failed): only then
  // may a caller read in its place.
  bool handed_over();
  // A caller that sent its request, with read_mutex_ held and caller_reading_ set.
  void read_own_reply(const Take& take, const std::function<bool()>& done,
                      std::chrono::steady_clock::time_point deadline);
  // I/O thread: the socket is readable, writable or at its end.
  void on_ready();
  // I/O thread: hands the inbox to on_message until it stays empty. A caller that
  // leaves frames or a failure behind posts it.
  void pump();
  // With read_mutex_ held: reads what the socket holds and decodes every complete
  // frame into the inbox; a caller first waits up to kReplyWaitSlice for data to come.
  // False once the connection cannot be read on (read_failure_ says why).
  enum class Read { Available, WaitForData };
  bool read_locked(Read how);
  bool decode_locked();
  // I/O thread: sends what is queued, and acts on the outcome (a failure, or the last
  // frame of a finishing connection gone).
  void write_queued();
  // With send_mutex_ held: sends until the queue is empty or the socket would block;
  // the errno of a failed send, else 0.
  int flush_locked();
  // The failure sink: closes and reports `why` once (a finishing connection just
  // closes, and says it is done).
  void fail(Step step, const std::string& detail);
  void fail(const protocol::Error& why);
  void close_socket();

  EventLoop& loop_;
  std::optional<EventLoop::Watch> watch_;  // the socket in the loop's set, connecting or connected
  int fd_ = -1;  // the connected socket; set and closed on the I/O thread under the three locks
  Target target_;
  std::string peer_;
  Handlers handlers_;
  State state_ = State::Starting;
  // Connecting (I/O thread only).
  std::vector<Endpoint> endpoints_;
  std::size_t next_endpoint_ = 0;
  int connecting_fd_ = -1;
  std::string last_connect_error_;
  std::vector<protocol::Envelope> delivering_;  // the inbox taken, being handed to on_message (I/O thread only)
  std::function<void()> finished_;

  std::mutex interest_mutex_;
  std::uint32_t interest_ = 0;        // the epoll events the set watches fd_ for
  bool owner_reads_ = true;           // want_reads()
  std::size_t pending_replies_ = 0;   // Pending calls not settled yet
  bool caller_reading_ = false;       // a caller reads the socket itself: no read interest
  bool write_held_up_ = false;        // a queued frame waits for the socket to take more
  bool reads_ended_ = false;          // finishing: nothing is read any more

  // The read side, shared with call_now()'s callers: who reads the socket, and into
  // what. Held by a caller for as long as its reply takes.
  std::mutex read_mutex_;
  bool readable_ = false;  // open: call_now() may read the socket
  std::vector<std::byte> read_buffer_;
  std::size_t read_filled_ = 0;

  // What was read, for the I/O thread; held for moments only, never across a wait.
  std::mutex inbox_mutex_;
  std::vector<protocol::Envelope> inbox_;        // decoded, for on_message
  bool delivering_now_ = false;                  // the I/O thread is handing frames it took from the inbox on
  std::optional<protocol::Error> read_failure_;  // set with read_mutex_ held as well

  // The write side, shared with call_now()'s callers.
  std::mutex send_mutex_;
  bool sendable_ = false;  // open, and not finishing: call_now() may send
  std::deque<std::vector<std::byte>> write_queue_;
  std::size_t write_offset_ = 0;  // of the queue's front, sent already
  std::atomic<std::chrono::steady_clock::rep> last_sent_{0};
};

}  // namespace aquapool::client::tcp
