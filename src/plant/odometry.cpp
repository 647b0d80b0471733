#include "plant/odometry.hpp"

#include "core/diff_drive.hpp"

namespace wmr {

void Odometry::update(double right_travel, double left_travel) {
  // The travel over one update is a twist held for unit time: the distance and the turn.
  const Twist displacement = wheels_to_twist(geometry_, {right_travel, left_travel});
  pose_ = integrate_unicycle(pose_, displacement, 1.0);
}

}  // namespace wmr
