#include "control/controllers/kanayama.hpp"

#include <cmath>

#include "core/angles.hpp"

namespace wmr {

ReferenceMotion reference_motion(const ReferenceSample& reference, double held_heading) {
  const Vec2& v = reference.velocity;
  const Vec2& a = reference.acceleration;
  const double speed_sq = v.squaredNorm();
  ReferenceMotion motion;
  motion.pose = {reference.position.x(), reference.position.y(), held_heading};
  if (std::sqrt(speed_sq) <= kStandingSpeed) return motion;
  motion.pose.theta = std::atan2(v.y(), v.x());
  // The heading's rate: the curvature (v x a) / |v|^3 times the speed |v|.
  motion.twist = {std::sqrt(speed_sq), (v.x() * a.y() - v.y() * a.x()) / speed_sq};
  return motion;
}

Twist kanayama_twist(const KanayamaParams& params, const Pose2& pose,
                     const ReferenceMotion& reference) {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const double dx = reference.pose.x - pose.x;
  const double dy = reference.pose.y - pose.y;
  const double e_x = c * dx + s * dy;
  const double e_y = -s * dx + c * dy;
  const double e_theta = wrap_angle(reference.pose.theta - pose.theta);
  const double v_r = reference.twist.linear;
  return {v_r * std::cos(e_theta) + params.k_x * e_x,
          reference.twist.angular + v_r * (params.k_y * e_y + params.k_theta * std::sin(e_theta))};
}

ControlDecision KanayamaController::decide(double /*t*/, const Pose2& pose,
                                           const ReferenceSample& reference) {
  const ReferenceMotion motion = reference_motion(reference, held_heading_.value_or(pose.theta));
  held_heading_ = motion.pose.theta;
  return {.request = kanayama_twist(params_, pose, motion)};
}

std::unique_ptr<Controller> make_controller(const KanayamaParams& params,
                                            const ControllerContext& /*context*/) {
  return std::make_unique<KanayamaController>(params);
}

}  // namespace wmr
