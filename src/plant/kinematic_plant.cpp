#include "plant/kinematic_plant.hpp"

#include "core/diff_drive.hpp"

namespace wmr {

void KinematicPlant::reset(const Pose2& pose) {
  pose_ = pose;
  wheels_ = {};
}

void KinematicPlant::advance(double dt) {
  pose_ = integrate_unicycle(pose_, wheels_to_twist(geometry_, wheels_), dt);
}

}  // namespace wmr
