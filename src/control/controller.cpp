#include "control/controller.hpp"

#include <cmath>

#include "core/angles.hpp"

namespace wmr {

CarrotErrors carrot_errors(const Pose2& pose, const Vec2& carrot, double rho) {
  CarrotErrors e;
  e.e_x = carrot.x() - pose.x;
  e.e_y = carrot.y() - pose.y;
  // sqrt, not hypot: the squares cannot overflow for any finite scenario, and it is faster.
  e.distance = std::sqrt(e.e_x * e.e_x + e.e_y * e.e_y);
  e.e_l = e.distance - rho;
  e.e_theta = wrap_angle(std::atan2(e.e_y, e.e_x) - pose.theta);
  return e;
}

}  // namespace wmr
