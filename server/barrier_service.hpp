#pragma once
// Swap barriers on the I/O thread: BarrierBoard's rules plus the timer that releases
// a barrier nobody completes. Releases go out through `deliver`, stamped to be
// presented `present_lead` after the release on the server clock.

#include <chrono>
#include <functional>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include "protocol/messages.hpp"
#include "server/barrier.hpp"

namespace aquapool::server {

struct Metrics;

class BarrierService {
 public:
  using Deliver = std::function<void(MemberId, const protocol::BarrierRelease&)>;

  BarrierService(boost::asio::io_context& io, std::chrono::milliseconds timeout,
                 std::chrono::milliseconds present_lead, Metrics& metrics, Deliver deliver);

  // The caller has checked that the group is named and expected is at least 1.
  void arrive(MemberId member, const protocol::BarrierArrive& arrive);
  void remove_member(MemberId member);
  void stop();

 private:
  void dispatch(const std::vector<BarrierReleaseEvent>& events);
  void schedule();

  BarrierBoard board_;
  boost::asio::steady_timer timer_;
  std::chrono::milliseconds present_lead_;
  Metrics& metrics_;
  Deliver deliver_;
  bool stopped_ = false;
};

}  // namespace aquapool::server
