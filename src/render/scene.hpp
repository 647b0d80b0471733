#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "model/robot_snapshot.hpp"

namespace wmr {

/// What stays the same through a run's frames.
struct SceneBackdrop {
  std::vector<Vec2> reference;  // the whole reference path [m], drawn in red
};

/// A robot to draw: its model, its configuration, and whether it is the translucent ghost.
struct RobotInScene {
  const RobotDescription* model = nullptr;
  RobotSnapshot state;
  bool ghost = false;
};

/// A path driven so far.
struct TrailInScene {
  std::vector<Vec2> points;  // [m]
  Eigen::Vector3f colour{0.1f, 0.25f, 0.95f};
  bool dashed = false;
};

/// What one frame shows on top of the backdrop.
struct FrameContent {
  std::vector<RobotInScene> robots;
  std::vector<TrailInScene> trails;
  std::optional<Vec2> carrot;     // [m]
  std::vector<Vec2> carrot_from;  // [m], each robot's R, joined to the carrot by a segment
  std::vector<std::string> text;  // overlay lines, top left
};

/// Colours of the scene, shared with the tests that look for them.
namespace scene_colour {
inline const Eigen::Vector3f kBackground{0.94f, 0.94f, 0.92f};  // the ground
inline const Eigen::Vector3f kGrid{0.78f, 0.78f, 0.76f};
inline const Eigen::Vector3f kReference{0.85f, 0.08f, 0.08f};
inline const Eigen::Vector3f kTrail{0.10f, 0.25f, 0.95f};
inline const Eigen::Vector3f kGhostTrail{0.60f, 0.30f, 0.80f};
inline const Eigen::Vector3f kAlternateTrail{0.95f, 0.50f, 0.05f};
inline const Eigen::Vector3f kCarrot{1.00f, 0.55f, 0.00f};
}  // namespace scene_colour

}  // namespace wmr
