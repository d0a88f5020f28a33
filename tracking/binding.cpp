#include "tracking/binding.hpp"

namespace aquapool::tracking {
namespace {

pools::Vec3 to_vec3(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

const Pose* pose_for(const pools::ProjectorElement& projector, std::span<const std::optional<Pose>> poses) {
  if (projector.sensor < 0) return nullptr;
  const auto index = static_cast<std::size_t>(projector.sensor);
  if (index >= poses.size() || !poses[index]) return nullptr;
  return &*poses[index];
}

}  // namespace

TrackedView bind_eyes(const pools::PipeElement& pipe, std::span<const pools::ProjectorElement> projectors,
                      std::span<const std::optional<Pose>> poses) {
  TrackedView view{pipe, {projectors.begin(), projectors.end()}};
  for (auto& projector : view.projectors) {
    if (const Pose* head = pose_for(projector, poses)) {
      projector.eye = to_vec3(eyes_of(*head, projector.head_to_eye, projector.eye_separation).centre);
    }
  }
  const std::uint32_t channels = std::min<std::uint32_t>(pipe.channel_count, pools::kMaxChannels);
  for (std::uint32_t c = 0; c < channels; ++c) {
    auto& channel = view.pipe.channels[c];
    if (channel.projector >= projectors.size()) continue;  // render_frame reports it
    const auto& configured = projectors[channel.projector];
    const Pose* head = pose_for(configured, poses);
    if (!head) continue;
    const Eyes eyes = eyes_of(*head, configured.head_to_eye, configured.eye_separation);
    pools::ProjectorElement own = configured;
    switch (channel.eye) {
      case pools::Eye::Mono: own.eye = to_vec3(eyes.centre); break;
      case pools::Eye::Left: own.eye = to_vec3(eyes.left); break;
      case pools::Eye::Right: own.eye = to_vec3(eyes.right); break;
    }
    channel.projector = static_cast<std::uint32_t>(view.projectors.size());
    channel.eye = pools::Eye::Mono;
    view.projectors.push_back(own);
  }
  return view;
}

}  // namespace aquapool::tracking
