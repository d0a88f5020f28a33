#include "render/view.hpp"

#include <Eigen/Geometry>
#include <string>

#include "render/error.hpp"

namespace aquapool::render {

namespace {

pools::Vec3 to_vec3(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

}  // namespace

pools::ProjectorElement projector_for_view(const View& view, std::uint32_t width, std::uint32_t height) {
  if (width == 0 || height == 0) {
    throw RenderError("projector_for_view: size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is empty");
  }
  const Eigen::Vector3d eye(view.eye.data());
  const Eigen::Vector3d center(view.screen_center.data());
  const Eigen::Vector3d normal = (eye - center).normalized();
  const Eigen::Vector3d right = Eigen::Vector3d::UnitY().cross(normal).normalized();
  const Eigen::Vector3d up = normal.cross(right);
  const double half_h = view.screen_height / 2;
  const double half_w = half_h * static_cast<double>(width) / static_cast<double>(height);

  pools::ProjectorElement p;
  p.eye = to_vec3(eye);
  p.lower_left = to_vec3(center - half_w * right - half_h * up);
  p.lower_right = to_vec3(center + half_w * right - half_h * up);
  p.upper_left = to_vec3(center - half_w * right + half_h * up);
  p.near_plane = static_cast<float>(view.near_plane);
  p.far_plane = static_cast<float>(view.far_plane);
  return p;
}

pools::PipeElement single_channel_pipe(std::uint32_t width, std::uint32_t height, pools::Eye eye) {
  pools::PipeElement pipe;
  pipe.width = width;
  pipe.height = height;
  pipe.channel_count = 1;
  pipe.channels[0] = {.x = 0, .y = 0, .width = width, .height = height, .eye = eye, .projector = 0};
  return pipe;
}

pools::PipeElement side_by_side_stereo_pipe(std::uint32_t width, std::uint32_t height) {
  if (width % 2 != 0) {
    throw RenderError("side_by_side_stereo_pipe: width " + std::to_string(width) + " must be even");
  }
  const std::uint32_t half = width / 2;
  pools::PipeElement pipe;
  pipe.width = width;
  pipe.height = height;
  pipe.channel_count = 2;
  pipe.channels[0] = {.x = 0, .y = 0, .width = half, .height = height, .eye = pools::Eye::Left, .projector = 0};
  pipe.channels[1] = {.x = half, .y = 0, .width = half, .height = height, .eye = pools::Eye::Right, .projector = 0};
  return pipe;
}

}  // namespace aquapool::render
