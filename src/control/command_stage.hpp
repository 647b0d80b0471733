#pragma once

#include <optional>

#include "control/controller.hpp"
#include "control/drive_limits.hpp"
#include "core/types.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// What the command stage after every controller is set up with.
struct CommandSettings {
  DiffDriveGeometry geometry;             // what the controller believes r and b are
  double rho = 0.05;                      // [m], the carrot gap of the logged e_l
  std::optional<double> max_wheel_speed;  // [rad/s], both wheels scaled by one factor
  DriveLimits limits;                     // controller.limits
};

/// Scales both wheel speeds by one factor so that neither exceeds `max_speed` [rad/s].
/// Returns the factor, which is 1 when no wheel was over the limit. Keeps the curvature.
double limit_wheel_speeds(WheelSpeeds& wheels, double max_speed);

/// The one stage between any controller and the plant, so that no controller has to remember
/// it: the paper's errors for the log, the wheel-speed limit, then the drive's limits (and the
/// wheel-speed limit again on what they let through), at the controller period.
class CommandStage {
 public:
  /// `dt` [s] is the controller period. A stage starts at rest: make one for each run.
  CommandStage(const CommandSettings& settings, double dt);

  /// The command that `decision`, taken at `pose` toward `reference`, becomes.
  ControlCommand command(const ControlDecision& decision, const Pose2& pose,
                         const ReferenceSample& reference);

 private:
  // Scales the command's wheels to the wheel-speed limit and sets its limit_scale.
  void limit_wheels(ControlCommand& command) const;
  // Sets the command's twist, wheels and limit_scale from `twist`, through the wheel limit.
  void drive_twist(const Twist& twist, ControlCommand& command) const;

  CommandSettings settings_;
  AxisLimiter linear_, angular_;
  double dt_;  // [s], the controller period
};

}  // namespace wmr
