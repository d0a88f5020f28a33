#include "client/tcp/request_table.hpp"

#include <vector>

namespace aquapool::client::tcp {

std::uint32_t RequestTable::next_id() {
  // After 2^31 requests the ids wrap; one still in flight then is skipped.
  while (next_id_ == 0 || next_id_ >= kFirstDirectId || requests_.contains(next_id_)) {
    next_id_ = next_id_ >= kFirstDirectId ? 1 : next_id_ + 1;
  }
  return next_id_++;
}

std::uint32_t RequestTable::add(Request request, Clock::time_point now) {
  const auto id = next_id();
  const auto deadline = now + request.timeout;
  deadlines_.emplace(deadline, id);
  requests_.emplace(id, Entry{std::move(request), deadline});
  return id;
}

bool RequestTable::resolve(std::uint32_t id, const protocol::Message& reply) {
  const auto it = requests_.find(id);
  if (it == requests_.end()) return false;
  if (it->second.request.release && !std::holds_alternative<protocol::ErrorMessage>(reply)) return false;
  finish(id, reply);
  return true;
}

std::size_t RequestTable::release(const protocol::BarrierRelease& release) {
  std::vector<std::uint32_t> released;
  for (const auto& [id, entry] : requests_) {
    const auto& awaited = entry.request.release;
    // A release of a later frame (the group was ahead of this member) ends the wait
    // as well: the member continues from the frame it names.
    if (awaited && awaited->group == release.group && awaited->frame <= release.frame) released.push_back(id);
  }
  for (const auto id : released) finish(id, release);
  return released.size();
}

std::size_t RequestTable::expire(Clock::time_point now) {
  std::vector<std::uint32_t> due;
  for (const auto& [deadline, id] : deadlines_) {
    if (deadline > now) break;
    due.push_back(id);
  }
  for (const auto id : due) {
    const auto& request = requests_.at(id).request;
    const auto message = "no reply to " + request.what + " from " + peer_ + " within " +
                         std::to_string(request.timeout.count()) + " ms";
    finish(id, protocol::ErrorMessage{protocol::ErrorCode::Timeout, message});
  }
  return due.size();
}

void RequestTable::fail_all(const protocol::ErrorMessage& error) {
  auto failed = std::move(requests_);
  requests_.clear();
  deadlines_.clear();
  for (auto& [id, entry] : failed) entry.request.done(error);
}

std::optional<RequestTable::Clock::time_point> RequestTable::next_deadline() const {
  if (deadlines_.empty()) return std::nullopt;
  return deadlines_.begin()->first;
}

void RequestTable::finish(std::uint32_t id, const protocol::Message& reply) {
  auto node = requests_.extract(id);
  deadlines_.erase({node.mapped().deadline, id});
  node.mapped().request.done(reply);
}

}  // namespace aquapool::client::tcp
