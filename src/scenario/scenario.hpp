#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "control/controller_spec.hpp"
#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "plant/physics_params.hpp"
#include "scenario/render_params.hpp"
#include "sim/metrics.hpp"
#include "sim/simulation.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// A validated scenario: everything a run needs, fixed before the run starts.
struct Scenario {
  std::string name;                               // used for the default output folder
  std::filesystem::path source;                   // the file it was read from
  SimulationTiming timing;                        // duration and controller dt
  Pose2 initial_pose;                             // [m, m, rad]
  std::shared_ptr<const RobotDescription> model;  // the URDF robot: the one source of r and b
  DiffDriveGeometry robot;                        // the true r and b, from the model
  DiffDriveGeometry controller_geometry;          // what the controller (and odometry) believe
  PhysicsParams physics;                          // the Bullet plant's settings
  ControllerSpec controller;          // the type to run, and every controller's parameters
  bool allow_unstable_gains = false;  // lets gains have the sign that does not converge
  TrajectoryParams trajectory;
  MetricsParams metrics;
  RenderParams render;  // frames; enabled by a `render:` section or --render
};

/// The largest number of controller steps a scenario may ask for.
inline constexpr std::size_t kMaxSteps = 1'000'000;

}  // namespace wmr
