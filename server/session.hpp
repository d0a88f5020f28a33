#pragma once
// One client connection, shaped like the Asio HTTP server example: do_read/on_read
// and do_write/on_write pairs, one failure sink, a deadline on every wait.
//
// Output goes out the way Redis writes to a client: while nothing is in flight, a
// message is sent at once with one non-blocking send; only the rest of a short
// write waits for the socket in an asynchronous write, and it is the one message in
// flight. Replies wait in a short queue (while it
// is full the session stops reading, so a client that never reads cannot grow it);
// pool updates for a busy connection are not queued at all but marked in that
// pool's DirtySet and sent as one coalesced Update when the connection drains. So a
// session holds at most one in-flight message, a few replies and one bit per
// subscribed element, however slow its peer is, and never delays anyone else.
//
// Nothing here arms a timer: the waits' deadlines are checked by one periodic sweep
// over all sessions (check_timeouts, driven by server/timeout_sweep.hpp), so a read
// or a write costs no timer-heap work or timerfd call.
//
// All methods run on the server's one I/O thread.

#include <boost/asio/ip/tcp.hpp>
#include <boost/system/error_code.hpp>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "pools/pool.hpp"
#include "protocol/messages.hpp"
#include "server/pool_registry.hpp"
#include "server/send_batch.hpp"
#include "server/server_context.hpp"

namespace aquapool::protocol {
struct RoleRights;
}

namespace aquapool::server {

class Session : public std::enable_shared_from_this<Session>, public Subscriber, public SendBatch::Sender {
 public:
  Session(boost::asio::ip::tcp::socket socket, ServerContext& context, std::uint64_t id);

  std::uint64_t id() const { return id_; }

  // Sends the Challenge and starts reading.
  void start();
  // Closes the connection now, without draining output. Idempotent.
  void stop(std::string_view reason);

  void send_barrier_release(const protocol::BarrierRelease& release);
  void on_commit(CommitUpdate& update) override;
  // A fan-out's send of this session's update went (server/send_batch.hpp).
  void sent(SharedBytes frame, std::size_t bytes, int error) override;
  // Acts on the wait that passed its deadline by `now_ns` (steady clock): handshake,
  // idle input, a write in flight, or the linger of a closing connection.
  void check_timeouts(std::int64_t now_ns);

 private:
  enum class State { AwaitingHandshake, Ready, Closing, Stopped };

  // A queued reply. A ClockPong is stamped (t3) when its write starts, not when it
  // is queued, so time spent waiting behind an update does not skew the client's
  // clock estimate.
  struct Outgoing {
    SharedBytes frame;
    std::optional<protocol::Envelope> pong;
  };

  void do_read();
  void on_read(const boost::system::error_code& ec, std::size_t bytes);
  void process_input();
  void handle(protocol::Envelope&& envelope);
  void handle_handshake(std::uint32_t request_id, const protocol::Handshake& handshake);
  void handle_request(std::uint32_t request_id, protocol::Message& message);

  void on_allocate(std::uint32_t request_id, const protocol::Allocate& request);
  void on_attach(std::uint32_t request_id, const protocol::Attach& request);
  void on_list_pools(std::uint32_t request_id);
  // The pool, or null after sending the error: unknown pool, or not readable by the role.
  const pools::Pool* readable_pool(std::uint32_t request_id, std::uint32_t pool_id);
  void on_subscribe(std::uint32_t request_id, const protocol::Subscribe& request);
  void on_resume(std::uint32_t request_id, const protocol::Resume& request);
  void on_unsubscribe(std::uint32_t request_id, const protocol::Unsubscribe& request);
  void on_write_batch(std::uint32_t request_id, const protocol::WriteBatch& request);
  void on_barrier_arrive(std::uint32_t request_id, const protocol::BarrierArrive& request);
  void on_stats(std::uint32_t request_id);

  void send(std::uint32_t request_id, protocol::Message message);
  void send_error(std::uint32_t request_id, protocol::ErrorCode code, std::string message);
  // Sends the error, then closes once it is written.
  void close_with_error(std::uint32_t request_id, protocol::ErrorCode code, std::string message);
  void begin_close(std::string reason);
  bool replies_full() const;
  void queue(Outgoing outgoing);
  // Sends what is queued until the socket would block; the rest goes asynchronously.
  void do_write();
  SharedBytes next_frame();
  // Sends the frame now; false when (the rest of) it is left in flight, or the send
  // failed, which is handled after the caller returns (see fail_later).
  bool send_now(SharedBytes frame);
  // What a send of `frame` leaves, whoever made it (send_now, or a fan-out's batch):
  // `sent` bytes taken or `ec` failed. True when the frame went whole.
  bool after_send(SharedBytes frame, std::size_t sent, const boost::system::error_code& ec);
  void start_async_write(SharedBytes frame, std::size_t offset);
  void on_write(const boost::system::error_code& ec, std::size_t bytes);
  SharedBytes take_dirty_update();
  void finish_close();

  void on_handshake_timeout();
  void on_idle_timeout();
  void on_write_timeout();
  void on_linger_timeout();

  void fail(const boost::system::error_code& ec, std::string_view what);
  // fail(), from a handler of its own: a send fails inside on_commit (while the
  // registry walks its subscribers) or inside the input loop, where stopping now
  // would pull the session from under its caller.
  void fail_later(const boost::system::error_code& ec, std::string_view what);
  std::string who() const;

  boost::asio::ip::tcp::socket socket_;
  ServerContext& context_;
  const std::uint64_t id_;
  std::string peer_;
  State state_ = State::AwaitingHandshake;
  std::string close_reason_;

  protocol::Nonce server_nonce_{};
  std::string client_name_;
  std::string role_;
  const protocol::RoleRights* rights_ = nullptr;

  std::vector<std::byte> in_;
  std::size_t in_begin_ = 0;  // first byte not yet decoded
  std::size_t in_end_ = 0;    // end of the bytes read
  bool reading_ = false;
  bool input_paused_ = false;  // reply queue full: resumes when a write completes
  std::int64_t last_read_ns_ = 0;
  std::int64_t read_since_ns_ = 0;  // when the read in progress began (idle timeout)

  std::deque<Outgoing> replies_;
  std::size_t queued_bytes_ = 0;
  std::map<std::uint32_t, pools::DirtySet> dirty_;  // one per subscribed pool
  std::uint32_t last_dirty_pool_ = 0;
  bool writing_ = false;  // invariant: when false, replies_ and every dirty set are empty
  bool lingering_ = false;

  // Deadlines and start times on the steady clock (ns); 0 is none.
  std::int64_t handshake_deadline_ns_ = 0;
  std::int64_t write_since_ns_ = 0;  // an asynchronous write is in flight since then
  std::int64_t linger_deadline_ns_ = 0;
};

}  // namespace aquapool::server
