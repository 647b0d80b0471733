#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "model/robot_snapshot.hpp"
#include "plant/registry.hpp"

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
  // The chassis (the box visuals) in this colour instead of the URDF's, to tell plants apart.
  std::optional<Eigen::Vector3f> body_colour;
};

/// A path driven so far.
struct TrailInScene {
  std::vector<Vec2> points;  // [m]
  Eigen::Vector3f colour{0.1f, 0.25f, 0.95f};
  bool dashed = false;
};

/// A row of the text panel: a swatch of a plant's colour (its legend) and its numbers.
struct PlantLabel {
  std::string text;
  Eigen::Vector3f colour;
  bool dashed = false;  // the plant's trail is dashed (the ghost)
};

/// What one frame shows on top of the backdrop. With any text, a panel below the scene
/// (never over it) holds the time, the legend of the reference and the carrot, a scale bar
/// (from above), and one row per plant.
struct FrameContent {
  std::vector<RobotInScene> robots;
  std::vector<TrailInScene> trails;
  std::optional<Vec2> carrot;     // [m]
  std::vector<Vec2> carrot_from;  // [m], each robot's R, joined to the carrot by a segment
  std::string time_text;          // the panel's first row; the panel is drawn when not empty
  std::vector<PlantLabel> labels;
};

/// Colours of the scene, shared with the tests that look for them.
namespace scene_colour {
inline const Eigen::Vector3f kBackground{0.94f, 0.94f, 0.92f};  // the ground
inline const Eigen::Vector3f kGrid{0.78f, 0.78f, 0.76f};
inline const Eigen::Vector3f kReference{0.85f, 0.08f, 0.08f};
inline const Eigen::Vector3f kTrail{0.10f, 0.25f, 0.95f};
inline const Eigen::Vector3f kCarrot{1.00f, 0.55f, 0.00f};
inline const Eigen::Vector3f kAxisX{0.90f, 0.10f, 0.10f};  // the world's x axis, red as in RViz
inline const Eigen::Vector3f kAxisY{0.10f, 0.65f, 0.15f};  // and its y axis, green
inline const Eigen::Vector3f kPanel{1.00f, 1.00f, 1.00f};  // the text panel below the scene
inline const Eigen::Vector3f kText{0.10f, 0.10f, 0.10f};
inline const Eigen::Vector3f kOtherPlant{0.40f, 0.40f, 0.40f};  // a plant not listed
/// The body and trail colour of the plant called `plant`: its declaration's (src/plant/<name>/
/// plant.cmake), each far from the others', the reference's and the carrot's.
inline Eigen::Vector3f of_plant(std::string_view plant) {
  const PlantDeclaration* declared = find_plant_declaration(plant);
  if (!declared) return kOtherPlant;
  return {declared->colour[0], declared->colour[1], declared->colour[2]};
}
}  // namespace scene_colour

}  // namespace wmr
