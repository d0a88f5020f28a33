#pragma once
// The requests in flight to one server, by request id. Each waits for its reply until
// its deadline and ends exactly once: by the server's reply, by the deadline passing
// (Timeout, naming the request and its limit), or by the whole table failing at once
// with the error its owner gives (the connection closed, the client is closing).
//
// A BarrierArrive is the one request a push answers: it ends on a BarrierRelease of
// its group for its frame or a later one (the server sends those with request id 0);
// a reply with its own id ends it only when that reply is an Error.
//
// No sockets, no clock, no threads of its own: time comes in as a value (`now`), and
// the owner (client/tcp_transport.cpp) calls it from its I/O thread only and arms one
// timer at next_deadline() to call expire(). A completion runs inside the call that
// ended its request, after the request left the table, so it may add new requests.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>

#include "protocol/messages.hpp"

namespace aquapool::client::tcp {

// Request ids from here up belong to the calls a caller thread sends itself
// (client/tcp/direct_calls.hpp); the table's own stay below.
inline constexpr std::uint32_t kFirstDirectId = 0x8000'0000;

class RequestTable {
 public:
  using Clock = std::chrono::steady_clock;
  // Gets the server's reply, or an ErrorMessage when the request failed on this side.
  using Completion = std::function<void(const protocol::Message& reply)>;

  // The release a BarrierArrive waits for.
  struct AwaitedRelease {
    std::string group;
    std::uint64_t frame = 0;
  };

  struct Request {
    std::string what;  // the request's type, for the timeout's message
    std::chrono::milliseconds timeout{0};
    Completion done;
    std::optional<AwaitedRelease> release;  // set for a BarrierArrive
  };

  // `peer` names the server in messages: "127.0.0.1:7400".
  explicit RequestTable(std::string peer) : peer_(std::move(peer)) {}

  // A fresh request id, never 0 (0 marks the server's pushes), never one in flight,
  // always below kFirstDirectId.
  // add() takes its own; this is for a request no reply of which the table tracks.
  std::uint32_t next_id();

  // Adds `request`, due at now + request.timeout; returns its id.
  std::uint32_t add(Request request, Clock::time_point now);

  // The server's reply to request `id`. False when no request took it: none with that
  // id is in flight (its deadline passed, or the table failed since), or it is a
  // BarrierArrive and the reply is not an Error.
  bool resolve(std::uint32_t id, const protocol::Message& reply);

  // Ends every BarrierArrive waiting for `release`; returns how many.
  std::size_t release(const protocol::BarrierRelease& release);

  // Ends every request due at or before `now` with Timeout; returns how many.
  std::size_t expire(Clock::time_point now);

  // Ends every request with `error`.
  void fail_all(const protocol::ErrorMessage& error);

  std::optional<Clock::time_point> next_deadline() const;
  std::size_t size() const { return requests_.size(); }

 private:
  struct Entry {
    Request request;
    Clock::time_point deadline;
  };

  // Takes request `id` out of the table and runs its completion with `reply`.
  void finish(std::uint32_t id, const protocol::Message& reply);

  std::string peer_;
  std::uint32_t next_id_ = 1;
  std::unordered_map<std::uint32_t, Entry> requests_;
  std::set<std::pair<Clock::time_point, std::uint32_t>> deadlines_;
};

}  // namespace aquapool::client::tcp
