#pragma once
// The render node's side of head tracking (docs/TRACKING.md): keeps the sensor pool's
// recent versions when the display's projectors name sensors, picks the version a
// frame draws as the sync mode picks data, predicts each head to the frame's present
// time and binds the eyes. A node whose projectors name no sensor subscribes to
// nothing and does nothing here.

#include <cstdint>
#include <memory>
#include <span>

#include "client/client.hpp"
#include "tracking/binding.hpp"
#include "tracking/prediction.hpp"
#include "tracking/sensor_history.hpp"
#include "tracking/stale_watch.hpp"

namespace aquapool::node {

struct HeadTrackingOptions {
  std::string sensor_pool = "sensors";
  tracking::Prediction prediction = tracking::Prediction::None;
  std::chrono::milliseconds stale_after{500};  // a sensor silent this long is reported stale
};

struct TrackedFrame {
  tracking::TrackedView view;
  std::int64_t sensor_time_ns = 0;  // newest sample time stamp the frame used (server clock); 0: none
};

class HeadTracking {
 public:
  // Subscribes to the sensor pool if some projector names a sensor and the pool exists
  // (if it does not, says so and leaves every eye as configured).
  HeadTracking(client::Client& client, const HeadTrackingOptions& options,
               std::span<const pools::ProjectorElement> projectors);

  bool active() const { return history_ != nullptr; }
  const tracking::SensorHistory* history() const { return history_.get(); }

  // The version a frame draws in each sync mode (null when none is held yet).
  tracking::SensorVersionPtr newest() const;
  tracking::SensorVersionPtr stamped_before(std::int64_t server_ns) const;
  // Barrier mode: meets the other members at barrier `group` for `frame` and returns
  // the sensor version all of them hold; the newest held if the barrier times out.
  tracking::SensorVersionPtr agreed(const std::string& group, std::uint64_t frame, std::uint32_t members,
                                    std::chrono::milliseconds timeout);

  // The pipe and projectors to draw with the heads of `version` predicted to
  // `present_server_ns`. Logs when a bound sensor goes stale or comes back.
  TrackedFrame apply(const tracking::SensorVersionPtr& version, const pools::PipeElement& pipe,
                     std::span<const pools::ProjectorElement> projectors, std::int64_t present_server_ns);

 private:
  client::Client& client_;
  HeadTrackingOptions options_;
  // Shared with the update callback, which the Client may run until it is destroyed.
  std::shared_ptr<tracking::SensorHistory> history_;
  tracking::StaleWatch stale_;
};

}  // namespace aquapool::node
