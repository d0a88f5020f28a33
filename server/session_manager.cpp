#include "server/session_manager.hpp"

#include <vector>

#include "server/session.hpp"

namespace aquapool::server {

void SessionManager::start(const std::shared_ptr<Session>& session) {
  sessions_.emplace(session->id(), session);
  session->start();
}

void SessionManager::remove(std::uint64_t id) { sessions_.erase(id); }

Session* SessionManager::find(std::uint64_t id) const {
  const auto it = sessions_.find(id);
  return it == sessions_.end() ? nullptr : it->second.get();
}

void SessionManager::check_timeouts(std::int64_t now_ns) {
  // A session that times out removes itself; work on a copy.
  std::vector<std::shared_ptr<Session>> sessions;
  sessions.reserve(sessions_.size());
  for (const auto& [id, session] : sessions_) sessions.push_back(session);
  for (const auto& session : sessions) session->check_timeouts(now_ns);
}

void SessionManager::stop_all() {
  // Each stop() calls remove(); work on a copy so the loop is not disturbed.
  const auto sessions = sessions_;
  for (const auto& [id, session] : sessions) session->stop("server shutting down");
  sessions_.clear();
}

}  // namespace aquapool::server
