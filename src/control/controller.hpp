#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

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

/// What a controller asks for at one step, before the command stage (control/command_stage.hpp)
/// limits it and fills in what the log needs.
struct ControlDecision {
  // A twist [m/s, rad/s], or wheel speeds [rad/s] for a law that decides those directly.
  std::variant<Twist, WheelSpeeds> request = Twist{};
  bool guard_cos = false;       // the paper's controller: the |cos e_theta| guard acted
  bool guard_distance = false;  // the paper's controller: the distance guard acted
};

/// Everything decided at one step, after the command stage, for the plant and the log.
struct ControlCommand {
  CarrotErrors errors;          // the paper's errors, whatever the controller acts on
  Twist twist;                  // [m/s, rad/s], after the limits
  WheelSpeeds wheels;           // [rad/s], after the limits
  double limit_scale = 1.0;     // factor applied by the wheel-speed limit (1 when inactive)
  bool guard_cos = false;       // the paper's controller: the |cos e_theta| guard acted
  bool guard_distance = false;  // the paper's controller: the distance guard acted
  bool drive_limited = false;   // the drive limits (controller.limits) changed the twist
  bool limited() const { return limit_scale < 1.0; }
};

/// What a controller is built with besides its own parameters.
struct ControllerContext {
  double rho = 0.05;                       // [m], the carrot gap of the logged e_l
  DiffDriveGeometry geometry;              // what the controller believes r and b are
  const Trajectory* trajectory = nullptr;  // the reference, for controllers that search it
};

/// What a plant reports of itself at one step, for a controller that looks past the pose.
struct PlantObservation {
  std::string_view plant;                      // the plant's name ("bullet")
  std::span<const std::string> channel_names;  // its own log channels, as its CSV names them
  std::span<const double> channels;            // their values at t_k, as the log holds them
  std::optional<WheelAngles> wheel_angles;     // [rad], the true ones; none without wheels
};

/// A tracking controller as the simulation loop sees it: one call per controller period.
class Controller {
 public:
  virtual ~Controller() = default;

  /// Forgets what earlier steps left behind (search positions, held headings); called
  /// before each run.
  virtual void reset() {}

  /// What to do at time `t` [s] for the robot at `pose` and the reference at that instant.
  /// The command stage after it applies the limits every controller shares.
  virtual ControlDecision decide(double t, const Pose2& pose, const ReferenceSample& reference) = 0;

  /// Whether the loop hands the plant's own state to observe() before each decide(). Off
  /// unless asked for: the laws of the paper see only the pose.
  virtual bool observes_plant() const { return false; }

  /// The plant's state at the step that decide() is called for next.
  virtual void observe(const PlantObservation& observation) { (void)observation; }
};

}  // namespace wmr
