#include "node/head_tracking.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

namespace aquapool::node {
namespace {

using protocol::ErrorCode;
using protocol::ProtocolError;

// Samples a prediction needs: three for constant acceleration.
constexpr std::size_t kPredictionSamples = 3;

tracking::SensorVersionPtr version_of(const pools::Pool& state) {
  auto v = std::make_shared<tracking::SensorVersion>();
  v->version = state.version();
  v->present_at_ns = state.present_at_ns();
  v->sensors.reserve(state.element_count());
  for (std::uint32_t i = 0; i < state.element_count(); ++i) v->sensors.push_back(pools::decode_sensor(state.element(i)));
  return v;
}

}  // namespace

HeadTracking::HeadTracking(client::Client& client, const HeadTrackingOptions& options,
                           std::span<const pools::ProjectorElement> projectors)
    : client_(client), options_(options),
      stale_(std::chrono::duration_cast<std::chrono::nanoseconds>(options.stale_after).count()) {
  if (std::none_of(projectors.begin(), projectors.end(), [](const auto& p) { return p.sensor >= 0; })) return;
  try {
    const auto pool = client.attach(options.sensor_pool);
    if (pool.kind() != protocol::PoolKind::Sensor) {
      throw ProtocolError(ErrorCode::InvalidArgument, "pool '" + options.sensor_pool + "' is not a sensor pool");
    }
    history_ = std::make_shared<tracking::SensorHistory>();
    client.subscribe(pool, [h = history_](const pools::Pool& state, const protocol::Update&) {
      h->push(version_of(state));
    });
    spdlog::info("node: head tracking from sensor pool '{}', prediction {}", options.sensor_pool,
                 tracking::prediction_name(options.prediction));
  } catch (const ProtocolError& e) {
    if (e.code() != ErrorCode::UnknownPool) throw;
    spdlog::warn("node: projectors name sensors but the server has no pool '{}'; their eyes stay as configured",
                 options.sensor_pool);
  }
}

tracking::SensorVersionPtr HeadTracking::newest() const { return history_ ? history_->newest() : nullptr; }

tracking::SensorVersionPtr HeadTracking::stamped_before(std::int64_t server_ns) const {
  return history_ ? history_->newest_stamped_before(server_ns) : nullptr;
}

tracking::SensorVersionPtr HeadTracking::agreed(const std::string& group, std::uint64_t frame, std::uint32_t members,
                                                std::chrono::milliseconds timeout) {
  if (!history_) return nullptr;
  const auto held = history_->newest();
  const auto release = client_.barrier(group, frame, held ? held->version : 0, members, timeout);
  if (!release) {
    spdlog::warn("node: sensor barrier '{}' frame {} not released in time", group, frame);
    return held;
  }
  return history_->at_version(release->version);
}

TrackedFrame HeadTracking::apply(const tracking::SensorVersionPtr& version, const pools::PipeElement& pipe,
                                 std::span<const pools::ProjectorElement> projectors, std::int64_t present_server_ns) {
  std::vector<std::optional<tracking::Pose>> poses;
  TrackedFrame frame;
  if (version) {
    poses.resize(version->sensors.size());
    const std::int64_t now = client_.server_now_ns();
    for (const auto& projector : projectors) {
      if (projector.sensor < 0 || static_cast<std::size_t>(projector.sensor) >= poses.size()) continue;
      const auto sensor = static_cast<std::uint32_t>(projector.sensor);
      if (poses[sensor]) continue;
      const auto samples = history_->samples(sensor, version->version, kPredictionSamples);
      if (samples.empty()) continue;
      poses[sensor] = tracking::predict(samples, present_server_ns, options_.prediction);
      frame.sensor_time_ns = std::max(frame.sensor_time_ns, samples.back().time_ns);
      if (const auto change = stale_.observe(sensor, version->sensors[sensor].timestamp_ns, now)) {
        if (*change == tracking::Freshness::Stale) {
          spdlog::warn("node: sensor {} is stale: no sample for {} ms; holding its last pose", sensor,
                       (now - version->sensors[sensor].timestamp_ns) / 1'000'000);
        } else {
          spdlog::info("node: sensor {} updates again", sensor);
        }
      }
    }
  }
  frame.view = tracking::bind_eyes(pipe, projectors, poses);
  return frame;
}

}  // namespace aquapool::node
