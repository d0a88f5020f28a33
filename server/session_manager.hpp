#pragma once
// Owns the live sessions, so the server can find one by id (barrier releases) and
// stop them all cleanly. A session removes itself when it stops.

#include <cstdint>
#include <map>
#include <memory>

namespace aquapool::server {

class Session;

class SessionManager {
 public:
  std::uint64_t next_id() { return next_id_++; }
  void start(const std::shared_ptr<Session>& session);
  void remove(std::uint64_t id);
  Session* find(std::uint64_t id) const;
  std::size_t size() const { return sessions_.size(); }
  // Session::check_timeouts on each (server/timeout_sweep.hpp).
  void check_timeouts(std::int64_t now_ns);
  void stop_all();

 private:
  std::map<std::uint64_t, std::shared_ptr<Session>> sessions_;
  std::uint64_t next_id_ = 1;
};

}  // namespace aquapool::server
