#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "core/types.hpp"

namespace wmr {

/// A camera as the two matrices GL uses, with the projection to pixels that tests check.
struct Camera {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        // world to eye
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  // eye to clip
  int width = 0;                                             // [px]
  int height = 0;                                            // [px]

  /// Where a world point lands in the image, in pixels from the top-left corner.
  Eigen::Vector2d project(const Eigen::Vector3d& world) const;
};

/// Orthographic, looking straight down, showing every point of `path` with `margin` [m] to
/// spare and the image's aspect ratio kept (metres are square).
Camera top_camera(const std::vector<Vec2>& path, int width, int height, double margin);

/// Orthographic, looking straight down on `centre` [m], `view_width` [m] across, the image's
/// aspect ratio kept: a robot stays the same readable size however long the path.
Camera follow_camera(const Vec2& centre, double view_width, int width, int height);

/// The ground [m] that an orthographic camera from above shows: its lower-left and
/// upper-right corners.
std::pair<Vec2, Vec2> ground_shown(const Camera& camera);

/// Perspective, from behind and above the robot at `pose`, looking ahead of it.
Camera chase_camera(const Pose2& pose, int width, int height);

}  // namespace wmr
