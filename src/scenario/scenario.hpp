#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/controller_spec.hpp"
#include "core/params.hpp"
#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "plant/physics_params.hpp"
#include "plant/plant_settings.hpp"
#include "plant/sensor_params.hpp"
#include "scenario/plot_params.hpp"
#include "scenario/render_params.hpp"
#include "sim/metrics.hpp"
#include "sim/simulation.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// One `--set KEY=VALUE`: a dotted key path and a YAML value that replaces it.
struct Override {
  std::string key;
  std::string value;
  std::string origin = "--set";  // what messages name it by ("--set", "--values")
};

/// What the controller believes of the robot, as scales of the model's r and b: a
/// deliberately miscalibrated controller (and odometry).
struct CalibrationParams {
  double wheel_radius_scale = 1.0;
  double track_width_scale = 1.0;

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.wheel_radius_scale, {.name = "wheel_radius_scale",
                                   .doc = "the controller's r over the model's",
                                   .range = positive()});
    v.field(s.track_width_scale, {.name = "track_width_scale",
                                  .doc = "the controller's b over the model's",
                                  .range = positive()});
  }
};

/// The robot as a scenario gives it (key `robot`): a URDF, and optionally r and b restated.
struct RobotParams {
  std::string model = "models/diff_drive.urdf";
  std::optional<double> wheel_radius;  // [m], if given it must agree with the model
  std::optional<double> track_width;   // [m]
  std::string left_wheel_joint;        // empty: the drive wheels found by their place
  std::string right_wheel_joint;
  std::string mesh_path;  // colon-separated folders where package:// meshes are looked for
  std::optional<double> motor_time_constant;  // [s], the kinematic plant's wheel lag
  CalibrationParams calibration;

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.model, {.name = "model",
                      .doc = "the robot's URDF; a relative path is looked up beside the "
                             "scenario, beside its folder, in the working folder, then among "
                             "wmr's own models"});
    v.field(s.wheel_radius, {.name = "wheel_radius",
                             .unit = "m",
                             .doc = "r, restated: it must agree with the model",
                             .range = positive(),
                             .default_text = "the model's"});
    v.field(s.track_width, {.name = "track_width",
                            .unit = "m",
                            .doc = "b, restated: it must agree with the model",
                            .range = positive(),
                            .default_text = "the model's"});
    v.field(s.left_wheel_joint,
            {.name = "left_wheel_joint",
             .doc = "the left driven joint; name both or neither",
             .default_text = "found by place: the two round wheels on the chassis about its y "
                             "axis, the left one on +y"});
    v.field(s.right_wheel_joint, {.name = "right_wheel_joint",
                                  .doc = "the right driven joint",
                                  .default_text = "found by place"});
    v.field(s.mesh_path,
            {.name = "mesh_path",
             .doc = "folders (colon-separated, relative ones from the scenario's) that hold the "
                    "packages of package:// meshes, searched before ROS_PACKAGE_PATH; frames "
                    "draw a mesh that is not found as its link's collision shapes",
             .default_text = "none: ROS_PACKAGE_PATH, then the folders that hold the URDF"});
    v.field(s.motor_time_constant,
            {.name = "motor_time_constant",
             .unit = "s",
             .doc = "the kinematic plant's wheels follow their commands with this first-order "
                    "lag, like a drive's; the physics plants have their own motors",
             .range = positive(),
             .default_text = "none: the ideal unicycle"});
    nested(v, s.calibration,
           {.name = "calibration", .doc = "what the controller believes of r and b"});
  }
};

/// A validated scenario: everything a run needs, fixed before the run starts. It is a plain
/// composition of the parameter structs, declared once in fields(), and what the model file
/// adds to them.
struct Scenario {
  std::string name;                   // used for the default output folder
  std::filesystem::path source;       // the file it was read from
  std::vector<Override> overrides;    // applied to the file's text, in order
  SimulationTiming timing;            // duration and controller dt
  Pose2 initial_pose;                 // [m, m, rad]
  RobotParams robot_params;           // the robot as the scenario gives it
  ControllerSpec controller;          // the type to run, and every controller's parameters
  bool allow_unstable_gains = false;  // lets gains have the sign that does not converge
  TrajectoryParams trajectory;
  PhysicsParams physics;  // the physics plant's settings, and every plant's runaway limits
  PlantParamsSet plants;  // each plant's own settings, a section each (plant/<name>/)
  SensorParams sensors;   // latency and encoders between every plant and the controller
  MetricsParams metrics;
  RenderParams render;  // frames; enabled by a `render:` section or --render
  PlotParams plots;     // the plots' formats
  // The physics step keys ("physics.dt", "mujoco.timestep") that the scenario leaves to their
  // defaults: the steps physics.step_refinement may refine.
  std::vector<std::string> default_step_keys;

  // From the model file.
  std::shared_ptr<const RobotDescription> model;  // the URDF robot: the one source of r and b
  DiffDriveGeometry robot;                        // the true r and b, from the model
  DiffDriveGeometry controller_geometry;          // what the controller (and odometry) believe

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.name, {.name = "name",
                     .doc = "names the default output folder: 1-100 letters, digits, _ - or .",
                     .default_text = "the file's stem"});
    v.field(s.timing.duration,
            {.name = "duration", .unit = "s", .range = positive(), .required = true});
    v.field(s.initial_pose, {.name = "initial_pose",
                             .unit = "m, m, rad",
                             .doc = "the pose of R, the axle midpoint, at t = 0",
                             .required = true});
    nested(v, s.robot_params,
           {.name = "robot", .doc = "the robot and what its controller believes"});
    v.section({.name = "controller", .doc = "the tracking controller"}, [&](auto& c) {
      c.field(s.controller.type,
              {.name = "type", .doc = "which controller runs", .choices = kControllerNames});
      c.field(s.timing.dt, {.name = "dt",
                            .unit = "s",
                            .doc = "controller period: each command is held for it",
                            .range = positive()});
      c.field(s.allow_unstable_gains, {.name = "allow_unstable_gains",
                                       .doc = "lets gains have the sign that does not converge"});
      ControllerSpec::fields(s.controller, c);
    });
    v.alternatives(s.trajectory, {.name = "trajectory",
                                  .doc = "the time-parametrised reference of the carrot",
                                  .required = true});
    nested(v, s.physics, {.name = "physics", .doc = "the physics plants"});
    std::apply(
        [&](auto&... own) {
          (nested(v, own,
                  {.name = std::decay_t<decltype(own)>::kName,
                   .doc = std::decay_t<decltype(own)>::kDoc}),
           ...);
        },
        s.plants);
    nested(v, s.sensors,
           {.name = "sensors",
            .doc = "feedback latency and wheel encoders, on every plant; none by default"});
    nested(v, s.metrics, {.name = "metrics", .doc = "how the metrics read a run"});
    nested(v, s.render, {.name = "render", .doc = "frames (the section turns them on)"});
    nested(v, s.plots, {.name = "plots", .doc = "the formats the plots are drawn in"});
  }
};

/// The largest number of controller steps a scenario may ask for.
inline constexpr std::size_t kMaxSteps = 1'000'000;

}  // namespace wmr
