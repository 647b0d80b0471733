#include "control/controllers/carrot_iol.hpp"

#include <Eigen/LU>
#include <cmath>

#include "core/angles.hpp"
#include "core/diff_drive.hpp"

namespace wmr {

namespace {

// Moves `value` away from zero to at least `floor` in magnitude, keeping its sign
// (zero counts as positive). Returns whether it had to.
bool hold_away_from_zero(double& value, double floor) {
  if (std::abs(value) >= floor) return false;
  value = std::signbit(value) ? -floor : floor;
  return true;
}

// The divisor that the chosen form puts in the error derivatives: d, or the paper's e_l.
double derivative_divisor(DerivativeForm form, const CarrotErrors& errors) {
  return form == DerivativeForm::kExact ? errors.distance : errors.e_l;
}

}  // namespace

ControlDecision linearizing_twist(const CarrotIolParams& params, const CarrotErrors& errors,
                                  const Vec2& carrot_velocity) {
  ControlDecision decision;
  // With D the divisor of the chosen form, eq. (6)-(9) read
  //   de_l/dt     = (e_x xr' + e_y yr') / D   - v d cos(e_theta) / D
  //   de_theta/dt = (e_x yr' - e_y xr') / D^2 + v d sin(e_theta) / D^2 - w
  // and setting them to K e gives v and w below. In the exact form D = d, and the d / D
  // factors are 1.
  double divisor = derivative_divisor(params.derivative_form, errors);
  double distance = errors.distance;
  decision.guard_distance = hold_away_from_zero(divisor, params.guard_min_distance);
  decision.guard_distance |= hold_away_from_zero(distance, params.guard_min_distance);

  double cos_heading = std::cos(errors.e_theta);
  decision.guard_cos = hold_away_from_zero(cos_heading, params.guard_min_cos);

  const double along = errors.e_x * carrot_velocity.x() + errors.e_y * carrot_velocity.y();
  const double across = errors.e_x * carrot_velocity.y() - errors.e_y * carrot_velocity.x();
  const double v = (along - params.k_l * errors.e_l * divisor) / (distance * cos_heading);
  const double w = (across + v * distance * std::sin(errors.e_theta)) / (divisor * divisor) -
                   params.k_theta * errors.e_theta;
  decision.request = Twist{v, w};
  return decision;
}

ControlDecision carrot_iol_decision(const CarrotIolParams& params, const Pose2& pose,
                                    const ReferenceSample& reference) {
  return linearizing_twist(params, carrot_errors(pose, reference.position, params.rho),
                           reference.velocity);
}

CarrotMatrices carrot_matrices(DerivativeForm form, const DiffDriveGeometry& geometry,
                               const Pose2& pose, const CarrotErrors& errors) {
  const double divisor = derivative_divisor(form, errors);
  const double divisor_sq = divisor * divisor;
  const double r = geometry.wheel_radius;
  const double b = geometry.track_width;
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const double a_term = r / (2.0 * divisor) * (errors.e_x * c + errors.e_y * s);
  const double b_term = r / (2.0 * divisor_sq) * (errors.e_x * s - errors.e_y * c);
  CarrotMatrices m;
  m.f1r << errors.e_x / divisor, errors.e_y / divisor, -errors.e_y / divisor_sq,
      errors.e_x / divisor_sq;
  m.f2 << -a_term, -a_term, -b_term - r / b, -b_term + r / b;
  return m;
}

WheelSpeeds carrot_iol_matrix_form(const CarrotIolParams& params, const DiffDriveGeometry& geometry,
                                   const Pose2& pose, const ReferenceSample& reference) {
  const CarrotErrors errors = carrot_errors(pose, reference.position, params.rho);
  const CarrotMatrices m = carrot_matrices(params.derivative_form, geometry, pose, errors);
  const Eigen::Vector2d error_vector{errors.e_l, errors.e_theta};
  const Eigen::Vector2d gains{params.k_l, params.k_theta};
  const Eigen::Vector2d u =
      m.f2.partialPivLu().solve(gains.asDiagonal() * error_vector - m.f1r * reference.velocity);
  return {u.x(), u.y()};
}

std::unique_ptr<Controller> make_controller(const CarrotIolParams& params,
                                            const ControllerContext& /*context*/) {
  return std::make_unique<CarrotIolController>(params);
}

}  // namespace wmr
