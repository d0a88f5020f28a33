#pragma once
// The sends of one commit's fan-out, made in one system call (io_uring) where the
// kernel allows it.
//
// Why: on a kernel that does not preempt inside system calls (PREEMPT_NONE, as the
// development machine's), a subscriber that a send() wakes runs as soon as that send() returns to
// user space, before the server sends to the next one: at 30 subscribers the server
// was switched out 15 times a commit, and each switch is CPU on both sides. One
// io_uring_enter carrying every send returns once, after the last; the woken
// subscribers run after it. The writer's ack does not go this way: it goes first, on
// its own, so that the writer does not wait for the fan-out (docs/COMPARE.md, issue
// 18, seventh pass).
//
// Where no ring can be set up (an old kernel, io_uring_disabled, a container whose
// seccomp policy refuses io_uring), every send goes out at once with send(), as it
// would without this class.
//
// One thread: the server's. No socket is owned here; the caller keeps each frame and
// its socket alive until flush() returns.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "protocol/codec.hpp"

struct io_uring;  // liburing's, kept out of this header

namespace aquapool::server {

class SendBatch {
 public:
  using SharedBytes = std::shared_ptr<const protocol::Bytes>;

  // Told how a send went, in the order the sends were added: the bytes the socket
  // took (0: it would block), or the errno of a send that failed.
  class Sender {
   public:
    virtual void sent(SharedBytes frame, std::size_t bytes, int error) = 0;

   protected:
    ~Sender() = default;
  };

  // `depth`: the most sends one system call carries; more go in several.
  // `use_ring`: false sends each at once (as where the kernel refuses a ring).
  explicit SendBatch(unsigned depth = 64, bool use_ring = true);
  ~SendBatch();
  SendBatch(const SendBatch&) = delete;
  SendBatch& operator=(const SendBatch&) = delete;

  // Whether sends go out together; why not, when they do not.
  bool batched() const { return ring_ != nullptr; }
  const std::string& why_not_batched() const { return why_not_; }

  // Sends `frame` on `socket` (non-blocking, no SIGPIPE): at the next flush(), or at
  // once without a ring (then `sender` is told at once).
  void add(int socket, SharedBytes frame, Sender& sender);
  // Makes the sends added since the last flush and tells each sender (a lone send is a
  // send()).
  void flush();

 private:
  struct Pending {
    int socket;
    SharedBytes frame;
    Sender* sender;
    int result = 0;  // bytes sent, or -errno
  };
  void send_now(int socket, SharedBytes frame, Sender& sender);
  void submit(std::size_t first, std::size_t count);
  // Tells `sender` how its send went from the kernel's answer: bytes sent, or -errno.
  static void tell(Sender& sender, SharedBytes frame, long result);

  unsigned depth_;
  std::unique_ptr<io_uring> ring_;  // null without a ring
  std::string why_not_;
  std::vector<Pending> pending_;
};

}  // namespace aquapool::server
