#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wmr {

namespace {

Eigen::Matrix4d orthographic(double left, double right, double bottom, double top, double near,
                             double far) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2.0 / (right - left);
  m(1, 1) = 2.0 / (top - bottom);
  m(2, 2) = -2.0 / (far - near);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

Eigen::Matrix4d perspective(double fov_y, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(fov_y / 2.0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0 * far * near / (near - far);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d side = forward.cross(up).normalized();
  const Eigen::Vector3d true_up = side.cross(forward);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = side.transpose();
  m.block<1, 3>(1, 0) = true_up.transpose();
  m.block<1, 3>(2, 0) = -forward.transpose();
  m(0, 3) = -side.dot(eye);
  m(1, 3) = -true_up.dot(eye);
  m(2, 3) = forward.dot(eye);
  return m;
}

}  // namespace

Eigen::Vector2d Camera::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector4d clip = projection * view * world.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1.0) / 2.0 * width, (1.0 - ndc.y()) / 2.0 * height};
}

Camera top_camera(const std::vector<Vec2>& path, int width, int height, double margin) {
  Vec2 low = path.empty() ? Vec2(-1, -1) : path.front();
  Vec2 high = low;
  for (const Vec2& p : path) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  low -= Vec2(margin, margin);
  high += Vec2(margin, margin);
  // Widen the short side so that a metre is as long across as it is up.
  const Vec2 centre = 0.5 * (low + high);
  const double aspect = static_cast<double>(width) / height;
  double half_w = 0.5 * (high.x() - low.x());
  double half_h = 0.5 * (high.y() - low.y());
  if (half_w / half_h < aspect) {
    half_w = half_h * aspect;
  } else {
    half_h = half_w / aspect;
  }
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.projection = orthographic(centre.x() - half_w, centre.x() + half_w, centre.y() - half_h,
                                   centre.y() + half_h, -10.0, 10.0);
  return camera;  // the view is the identity: x right, y up, looking down -z
}

Camera follow_camera(const Vec2& centre, double view_width, int width, int height) {
  const double half_w = 0.5 * view_width;
  const double half_h = half_w * static_cast<double>(height) / width;
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.projection = orthographic(centre.x() - half_w, centre.x() + half_w, centre.y() - half_h,
                                   centre.y() + half_h, -10.0, 10.0);
  return camera;
}

std::pair<Vec2, Vec2> ground_shown(const Camera& camera) {
  // Clip x = -1 and 1 (y likewise) back through the orthographic map: x_clip = a x + b.
  const Eigen::Matrix4d& p = camera.projection;
  const auto world = [](double a, double b, double clip) { return (clip - b) / a; };
  return {{world(p(0, 0), p(0, 3), -1.0), world(p(1, 1), p(1, 3), -1.0)},
          {world(p(0, 0), p(0, 3), 1.0), world(p(1, 1), p(1, 3), 1.0)}};
}

Camera chase_camera(const Pose2& pose, int width, int height) {
  const Eigen::Vector3d forward{std::cos(pose.theta), std::sin(pose.theta), 0.0};
  const Eigen::Vector3d robot{pose.x, pose.y, 0.1};
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.view = look_at(robot - 1.6 * forward + Eigen::Vector3d(0, 0, 1.1), robot + 0.6 * forward,
                        Eigen::Vector3d::UnitZ());
  camera.projection = perspective(50.0 * std::numbers::pi / 180.0,
                                  static_cast<double>(width) / height, 0.05, 100.0);
  return camera;
}

}  // namespace wmr
