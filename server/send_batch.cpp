#include "server/send_batch.hpp"

#include <liburing.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

namespace aquapool::server {

SendBatch::SendBatch(unsigned depth, bool use_ring) : depth_(std::max(depth, 1u)) {
  if (!use_ring) {
    why_not_ = "not asked for";
    return;
  }
  auto ring = std::make_unique<io_uring>();
  const int status = ::io_uring_queue_init(depth_, ring.get(), 0);
  if (status < 0) {
    why_not_ = std::string("io_uring_queue_init: ") + std::strerror(-status);
    return;
  }
  ring_ = std::move(ring);
}

SendBatch::~SendBatch() {
  if (ring_) ::io_uring_queue_exit(ring_.get());
}

void SendBatch::add(int socket, SharedBytes frame, Sender& sender) {
  if (!ring_) return send_now(socket, std::move(frame), sender);
  pending_.push_back({socket, std::move(frame), &sender});
}

void SendBatch::send_now(int socket, SharedBytes frame, Sender& sender) {
  const auto sent = ::send(socket, frame->data(), frame->size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  tell(sender, std::move(frame), sent >= 0 ? static_cast<long>(sent) : -errno);
}

void SendBatch::tell(Sender& sender, SharedBytes frame, long result) {
  // A socket that would block took nothing: not an error.
  const int error = result < 0 && result != -EAGAIN && result != -EWOULDBLOCK ? static_cast<int>(-result) : 0;
  sender.sent(std::move(frame), result > 0 ? static_cast<std::size_t>(result) : 0, error);
}

void SendBatch::flush() {
  if (pending_.size() == 1) {
    // One send wakes one subscriber: a ring saves nothing, and costs its own setting up.
    auto only = std::move(pending_.front());
    pending_.clear();
    return send_now(only.socket, std::move(only.frame), *only.sender);
  }
  for (std::size_t first = 0; first < pending_.size(); first += depth_) {
    submit(first, std::min<std::size_t>(depth_, pending_.size() - first));
  }
  // The senders last, in order, once every send has gone. A sender does not add here
  // (a short send goes on asynchronously, a failure is reported later).
  for (auto& send : pending_) tell(*send.sender, std::move(send.frame), send.result);
  pending_.clear();  // its storage kept for the next commit
}

void SendBatch::submit(std::size_t first, std::size_t count) {
  for (std::size_t i = first; i < first + count; ++i) {
    auto& send = pending_[i];
    io_uring_sqe* sqe = ::io_uring_get_sqe(ring_.get());  // the ring holds depth_ entries, and count <= depth_
    // MSG_DONTWAIT makes a send the socket cannot take fail with EAGAIN at once,
    // where io_uring would otherwise wait for the socket to take it.
    ::io_uring_prep_send(sqe, send.socket, send.frame->data(), send.frame->size(), MSG_DONTWAIT | MSG_NOSIGNAL);
    ::io_uring_sqe_set_data64(sqe, i);
  }
  // One call: submits them all and returns once each has completed (a send on a
  // non-blocking socket completes at once).
  int status = 0;
  do {
    status = ::io_uring_submit_and_wait(ring_.get(), static_cast<unsigned>(count));
  } while (status == -EINTR);
  std::size_t seen = 0;
  while (seen < count) {
    io_uring_cqe* cqe = nullptr;
    if (status < 0 || ::io_uring_wait_cqe(ring_.get(), &cqe) != 0) {
      // The ring failed (it cannot, short of memory): what has no completion is told
      // so, and the connections fail as a failed send() would make them.
      for (std::size_t i = first; i < first + count; ++i) {
        if (pending_[i].result == 0) pending_[i].result = status < 0 ? status : -EIO;
      }
      return;
    }
    pending_[::io_uring_cqe_get_data64(cqe)].result = cqe->res;
    ::io_uring_cqe_seen(ring_.get(), cqe);
    ++seen;
  }
}

}  // namespace aquapool::server
