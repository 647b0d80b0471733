#pragma once

#include <optional>
#include <string_view>

#include "core/types.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// The paper's tracking errors (eq. 5) of R relative to a reference point, with atan2 and
/// wrapping. The paper's controller acts on them; every other controller logs them too, so
/// that the e_l and e_theta columns mean the same for all.
struct CarrotErrors {
  double e_x = 0.0;       // [m]
  double e_y = 0.0;       // [m]
  double distance = 0.0;  // d [m]
  double e_l = 0.0;       // d - rho [m]
  double e_theta = 0.0;   // [rad], in (-pi, pi]
};

/// The errors of R = pose relative to the carrot.
CarrotErrors carrot_errors(const Pose2& pose, const Vec2& carrot, double rho);

/// Everything a controller decided at one step, for the log.
struct ControlCommand {
  CarrotErrors errors;          // the paper's errors, whatever the controller acts on
  Twist twist;                  // [m/s, rad/s], after the wheel-speed limit
  WheelSpeeds wheels;           // [rad/s], after the wheel-speed limit
  double limit_scale = 1.0;     // factor applied by the wheel-speed limit (1 when inactive)
  bool guard_cos = false;       // the paper's controller: the |cos e_theta| guard acted
  bool guard_distance = false;  // the paper's controller: the distance guard acted
  bool drive_limited = false;   // the drive limits (controller.limits) changed the twist
  bool limited() const { return limit_scale < 1.0; }
};

/// Scales both wheel speeds by one factor so that neither exceeds `max_speed` [rad/s].
/// Returns the factor, which is 1 when no wheel was over the limit. Keeps the curvature.
double limit_wheel_speeds(WheelSpeeds& wheels, double max_speed);

/// Turns a twist into wheel speeds through the one wheel-speed limit every controller shares,
/// and sets the command's twist, wheels and limit_scale from them.
void command_wheels(const DiffDriveGeometry& geometry, const Twist& twist,
                    const std::optional<double>& max_wheel_speed, ControlCommand& command);

/// What every controller shares: the wheel-speed limit and the gap used for the logged errors.
struct SharedControl {
  double rho = 0.05;                      // [m], the carrot gap of the logged e_l
  std::optional<double> max_wheel_speed;  // [rad/s]
};

/// What a controller is built with besides its own parameters.
struct ControllerContext {
  SharedControl shared;
  DiffDriveGeometry geometry;              // what the controller believes r and b are
  const Trajectory* trajectory = nullptr;  // the reference, for controllers that search it
};

/// The command for `twist` at `pose`: the paper's errors toward the reference (for the log),
/// then the wheels through the shared limit. The classic controllers end each step with it.
ControlCommand command_for_twist(const Twist& twist, const SharedControl& shared,
                                 const DiffDriveGeometry& geometry, const Pose2& pose,
                                 const ReferenceSample& reference);

/// A tracking controller as the simulation loop sees it: one call per controller period.
class Controller {
 public:
  virtual ~Controller() = default;

  /// Forgets what earlier steps left behind (search positions, held headings); called
  /// before each run.
  virtual void reset() {}

  /// The command at time `t` [s] for the robot at `pose` and the reference at that instant.
  virtual ControlCommand step(double t, const Pose2& pose, const ReferenceSample& reference) = 0;
};

}  // namespace wmr
