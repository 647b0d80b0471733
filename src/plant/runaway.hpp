#pragma once

#include <optional>
#include <string>

#include "model/robot_description.hpp"
#include "plant/physics_params.hpp"

namespace wmr {

/// How fast a robot may go before a plant reports that it ran away (the fault that stops a
/// run). The same limits hold on every plant, so that an unstable gain fails alike on all.
struct RunawayLimits {
  double speed = 0.0;  // [m/s], of the chassis
  double spin = 0.0;   // [rad/s], of the chassis about the vertical
};

/// physics.max_speed and physics.max_spin when set; otherwise three times the rim speed (and
/// the spin) that the wheel joints' URDF velocity limits allow, or 20 m/s and 100 rad/s when
/// the URDF gives none.
RunawayLimits runaway_limits(const RobotDescription& robot, const PhysicsParams& physics);

/// "the robot ran away: ..." when `speed` [m/s] or `spin` [rad/s] is past the limits, with
/// the time [s] at which it was first seen; otherwise nothing.
std::optional<std::string> runaway_fault(const RunawayLimits& limits, double speed, double spin,
                                         double t);

/// "the robot flipped: ..." when the chassis's `tilt` [rad] from upright is past
/// physics.max_tilt, or "the robot left the ground" / "sank into the ground" when R's `rise`
/// [m] from its resting height is past physics.max_height_change, with the time [s] it was
/// first seen; otherwise nothing. The same words on every physics plant.
std::optional<std::string> posture_fault(double tilt, double rise, const PhysicsParams& physics,
                                         double t);

}  // namespace wmr
