#pragma once

#include "model/robot_description.hpp"
#include "plant/plant.hpp"

namespace wmr::test {

/// The exact Coulomb steady state of the shipped robot (models/diff_drive.urdf) driven with
/// constant wheel speeds so fast that its wheels slide: a second method for the engines' sliding
/// friction, from the rigid-body balances alone (no time stepping, no contact solver).
///
/// In the steady state the chassis turns at a constant yaw rate r while R (the axle midpoint)
/// moves at a constant (u, v) in the chassis frame; every point of the robot circles the same
/// centre. The unknowns are u, v, r, the three normal loads and the caster's swivel angle. The
/// equations: the horizontal forces and the three moments about R balance the robot's
/// centripetal inertia (each link's mass at its centre, and the gyroscopic moments of the
/// spinning wheels), the normal loads carry its weight, and the caster wheel rolls without
/// sideslip (its swivel is free, so its only horizontal force is the one that turns the fork's
/// mass about the pivot). Each drive wheel's friction is friction x its load, against its
/// contact's slip velocity. The chassis stays level (Bullet's ground sinks 10 um).
struct SpinSlide {
  double forward_speed = 0.0;  // u [m/s], R's velocity along the chassis x axis
  double lateral_speed = 0.0;  // v [m/s], along its y axis (to the left wheel)
  double yaw_rate = 0.0;       // r [rad/s]
  double left_load = 0.0;      // [N], normal loads
  double right_load = 0.0;
  double caster_load = 0.0;
  double caster_angle = 0.0;  // [rad], the swivel's, 0 with the caster wheel trailing straight
  double residual = 0.0;      // the largest equation residual at the solution [N or N m]

  /// [m], the radius of R's circle.
  double radius() const;
};

/// Wheel speed pairs (left, right) [rad/s] at which the shipped robot's wheels slide for good,
/// both of them, at friction 0.1 and 0.3, and its motion settles to a steady turn: a spin in
/// place and three spins with a drift. (At (0, 10) and (4, 14) R's path at friction 0.1 is no
/// circle on either engine, 8 and 34 mm off the fitted one; at (-5, 5) and 0.3 the wheels grip.)
inline constexpr double kSpinSlideWheelSpeeds[4][2] = {
    {-10.0, 10.0}, {-10.0, 6.0}, {-14.0, 10.0}, {-4.0, 12.0}};

/// Solved by Newton's method (a finite-difference Jacobian, damped steps) from the rolling
/// robot's motion. `omega_left`, `omega_right` [rad/s] are the wheels' joint speeds, `gravity`
/// [m/s^2]. Throws std::runtime_error if it does not converge to 1e-10.
SpinSlide coulomb_spin_slide(const RobotDescription& robot, double friction, double omega_left,
                             double omega_right, double gravity = 9.81);

/// Holds `plant`, the shipped robot at `friction`, to coulomb_spin_slide at every pair of
/// kSpinSlideWheelSpeeds: its steady turn (steady_turn, from rest at the origin: 8 s to settle,
/// 4 s measured) must have the oracle's yaw rate and R's circle the oracle's radius, each as a
/// ratio within `yaw_tolerance` and `radius_tolerance` of 1. A failure (a GoogleTest
/// expectation) names the plant, the friction and the wheel speeds, with both values.
void expect_steady_spin_slides(Plant& plant, double friction, double yaw_tolerance,
                               double radius_tolerance);

}  // namespace wmr::test
