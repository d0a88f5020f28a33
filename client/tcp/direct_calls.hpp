#pragma once
// Requests a caller thread sent itself, straight into the socket, so that a blocking
// call (a write, above all) does not first wait for the I/O thread to wake up and
// send it. Whichever thread reads the reply (the caller itself, reading in the I/O
// thread's place, or the I/O thread) hands it over here by request id, and the
// caller, waiting on its Reply, wakes once.
//
// Their ids have the top bit set (kFirstDirectId and up); the RequestTable's ids stay
// below it, so a reply's id says which table it belongs to. A caller bounds its own
// wait (no timer on the I/O thread) and forgets its id when the deadline passes; a
// reply to a forgotten id is dropped like any late reply.
//
// Thread-safe: callers add, forget and resolve, the I/O thread resolves and fails.

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>

#include "client/tcp/request_table.hpp"
#include "protocol/messages.hpp"

namespace aquapool::client::tcp {

// One reply slot: set once by whichever thread ends the request; one caller waits.
class Reply {
 public:
  // False when it was set already.
  bool set(protocol::Message message);
  bool is_set();
  // The message once set, or nothing when `deadline` passed first.
  std::optional<protocol::Message> wait_until(std::chrono::steady_clock::time_point deadline);

 private:
  std::mutex mutex_;
  std::condition_variable set_;
  std::optional<protocol::Message> message_;
};

class DirectCalls {
 public:
  // A fresh id at or above kFirstDirectId, for a reply that will go to `reply`.
  std::uint32_t add(std::shared_ptr<Reply> reply);
  // The caller gave up on `id` (its deadline passed, or the send did not go out).
  // False when the reply was set meanwhile: then the caller takes it after all.
  bool forget(std::uint32_t id);
  // I/O thread: the server's reply to `id`; false when no caller waits for it.
  bool resolve(std::uint32_t id, protocol::Message message);
  // I/O thread: the connection ended; every waiting caller gets `error`.
  void fail_all(const protocol::ErrorMessage& error);

  static bool owns(std::uint32_t id) { return id >= kFirstDirectId; }

 private:
  std::mutex mutex_;
  std::uint32_t next_id_ = kFirstDirectId;
  std::unordered_map<std::uint32_t, std::shared_ptr<Reply>> waiting_;
};

}  // namespace aquapool::client::tcp
