#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/types.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// Which distance divides the error derivatives of the paper's eq. (6)-(9).
enum class DerivativeForm {
  kExact,  // d = |C_p - R|, the true derivative of d (DESIGN.md section 1, the default)
  kPaper,  // e_l = d - rho, as the paper prints it; singular where e_l -> 0
};

/// Parameters of the Follow-the-Carrot input-output linearising controller.
struct CarrotIolParams {
  double dt = 0.05;       // [s], controller period (zero-order hold)
  double rho = 0.05;      // [m], the distance gap held between R and the carrot
  double k_l = -0.1;      // [1/s], gain on e_l
  double k_theta = -2.0;  // [1/s], gain on e_theta
  DerivativeForm derivative_form = DerivativeForm::kExact;
  std::optional<double> max_wheel_speed;  // [rad/s], both wheels scaled by one factor
  // Guard for the singularity of f2 at |e_theta| = pi/2: |cos e_theta| is not allowed below
  // this in the division, which bounds the forward speed there.
  double guard_min_cos = 0.1;
  // Guard for d -> 0 (and, in the paper's form, e_l -> 0) [m]: the divisor is held at least
  // this far from zero, keeping its sign.
  double guard_min_distance = 1e-3;
};

/// The paper's tracking errors at one instant (eq. 5), with atan2 and wrapping.
struct CarrotErrors {
  double e_x = 0.0;       // [m]
  double e_y = 0.0;       // [m]
  double distance = 0.0;  // d [m]
  double e_l = 0.0;       // d - rho [m]
  double e_theta = 0.0;   // [rad], in (-pi, pi]
};

/// Everything the controller decided at one step, for the log.
struct CarrotCommand {
  CarrotErrors errors;
  Twist twist;                  // [m/s, rad/s], after the wheel-speed limit
  WheelSpeeds wheels;           // [rad/s], after the wheel-speed limit
  double limit_scale = 1.0;     // factor applied by the wheel-speed limit (1 when inactive)
  bool guard_cos = false;       // the |cos e_theta| guard acted
  bool guard_distance = false;  // the distance guard acted
  bool limited() const { return limit_scale < 1.0; }
};

/// The errors of R = pose relative to the carrot.
CarrotErrors carrot_errors(const Pose2& pose, const Vec2& carrot, double rho);

/// The linearising twist in closed form (DESIGN.md section 1), with the two guards.
/// Sets the guard flags of `command` and its twist; leaves the wheels untouched.
void linearizing_twist(const CarrotIolParams& params, const CarrotErrors& errors,
                       const Vec2& carrot_velocity, CarrotCommand& command);

/// Scales both wheel speeds by one factor so that neither exceeds `max_speed` [rad/s].
/// Returns the factor, which is 1 when no wheel was over the limit. Keeps the curvature.
double limit_wheel_speeds(WheelSpeeds& wheels, double max_speed);

/// The full control step: errors, linearising twist, wheel speeds, limit.
CarrotCommand carrot_iol_step(const CarrotIolParams& params, const DiffDriveGeometry& geometry,
                              const Pose2& pose, const ReferenceSample& reference);

/// The matrices of eq. (7)-(9): de/dt = f1R r_dot + f2 u, with the chosen derivative form.
struct CarrotMatrices {
  Eigen::Matrix2d f1r;
  Eigen::Matrix2d f2;
};
CarrotMatrices carrot_matrices(DerivativeForm form, const DiffDriveGeometry& geometry,
                               const Pose2& pose, const CarrotErrors& errors);

/// Eq. (10) solved with Eigen: u = f2^-1 (K e - f1R r_dot), with no guard and no limit.
/// A second method for the tests; the closed form above is what the simulation runs.
WheelSpeeds carrot_iol_matrix_form(const CarrotIolParams& params, const DiffDriveGeometry& geometry,
                                   const Pose2& pose, const ReferenceSample& reference);

/// The controller as an object: fixed parameters and geometry, one call per step.
class CarrotIolController {
 public:
  CarrotIolController(const CarrotIolParams& params, const DiffDriveGeometry& geometry)
      : params_(params), geometry_(geometry) {}

  CarrotCommand step(const Pose2& pose, const ReferenceSample& reference) const {
    return carrot_iol_step(params_, geometry_, pose, reference);
  }

 private:
  CarrotIolParams params_;
  DiffDriveGeometry geometry_;
};

}  // namespace wmr
