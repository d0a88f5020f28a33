#include "server/barrier_service.hpp"

#include <spdlog/spdlog.h>

#include "protocol/steady_clock.hpp"
#include "server/metrics.hpp"

namespace aquapool::server {

BarrierService::BarrierService(boost::asio::io_context& io, std::chrono::milliseconds timeout,
                               std::chrono::milliseconds present_lead, Metrics& metrics, Deliver deliver)
    : board_(timeout), timer_(io), present_lead_(present_lead), metrics_(metrics), deliver_(std::move(deliver)) {}

void BarrierService::arrive(MemberId member, const protocol::BarrierArrive& arrive) {
  if (stopped_) return;
  dispatch(board_.arrive(member, arrive.group, arrive.frame, arrive.version, arrive.expected, BarrierClock::now()));
  schedule();
}

void BarrierService::remove_member(MemberId member) {
  if (stopped_) return;
  dispatch(board_.remove_member(member));
  schedule();
}

void BarrierService::stop() {
  stopped_ = true;
  timer_.cancel();
}

void BarrierService::dispatch(const std::vector<BarrierReleaseEvent>& events) {
  for (const auto& event : events) {
    ++metrics_.barrier_releases;
    if (event.timed_out) {
      ++metrics_.barrier_timeouts;
      spdlog::warn("barrier '{}' frame {} timed out: released {} of {} expected members", event.group, event.frame,
                   event.members.size(), event.expected);
    }
    const auto present_at =
        protocol::steady_now_ns() + std::chrono::duration_cast<std::chrono::nanoseconds>(present_lead_).count();
    const protocol::BarrierRelease release{event.group, event.frame, event.version, present_at,
                                           static_cast<std::uint32_t>(event.members.size())};
    for (const MemberId member : event.members) deliver_(member, release);
  }
}

void BarrierService::schedule() {
  const auto next = board_.next_deadline();
  if (!next) {
    timer_.cancel();
    return;
  }
  if (timer_.expiry() == *next) return;  // already waiting for this deadline
  timer_.expires_at(*next);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || stopped_) return;
    dispatch(board_.expire(BarrierClock::now()));
    schedule();
  });
}

}  // namespace aquapool::server
