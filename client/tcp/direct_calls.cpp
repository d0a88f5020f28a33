#include "client/tcp/direct_calls.hpp"

#include <utility>
#include <vector>

namespace aquapool::client::tcp {

bool Reply::set(protocol::Message message) {
  {
    std::lock_guard lock(mutex_);
    if (message_) return false;
    message_ = std::move(message);
  }
  set_.notify_one();
  return true;
}

bool Reply::is_set() {
  std::lock_guard lock(mutex_);
  return message_.has_value();
}

std::optional<protocol::Message> Reply::wait_until(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  if (!set_.wait_until(lock, deadline, [this] { return message_.has_value(); })) return std::nullopt;
  return std::move(message_);
}

std::uint32_t DirectCalls::add(std::shared_ptr<Reply> reply) {
  std::lock_guard lock(mutex_);
  // After 2^31 calls the ids wrap within the upper half; one still waiting is skipped.
  while (next_id_ < kFirstDirectId || waiting_.contains(next_id_)) {
    next_id_ = next_id_ < kFirstDirectId ? kFirstDirectId : next_id_ + 1;
  }
  const auto id = next_id_++;
  waiting_.emplace(id, std::move(reply));
  return id;
}

bool DirectCalls::forget(std::uint32_t id) {
  std::lock_guard lock(mutex_);
  return waiting_.erase(id) == 1;
}

bool DirectCalls::resolve(std::uint32_t id, protocol::Message message) {
  std::shared_ptr<Reply> reply;
  {
    std::lock_guard lock(mutex_);
    const auto it = waiting_.find(id);
    if (it == waiting_.end()) return false;
    reply = std::move(it->second);
    waiting_.erase(it);
  }
  reply->set(std::move(message));
  return true;
}

void DirectCalls::fail_all(const protocol::ErrorMessage& error) {
  std::unordered_map<std::uint32_t, std::shared_ptr<Reply>> failed;
  {
    std::lock_guard lock(mutex_);
    failed.swap(waiting_);
  }
  for (auto& [id, reply] : failed) reply->set(error);
}

}  // namespace aquapool::client::tcp
