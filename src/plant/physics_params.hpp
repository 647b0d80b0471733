#pragma once

#include <cmath>
#include <cstddef>
#include <optional>

namespace wmr {

/// Where the controller's pose feedback comes from on the physics plant.
enum class Feedback {
  kGroundTruth,  // the simulated pose of R
  kOdometry,     // dead reckoning from the wheel joint angles, as encoders would give
};

/// Settings of the Bullet plant (scenario key `physics`). Defaults are documented in the
/// README and chosen so that a commanded circle stays a circle (see DESIGN.md section 4).
struct PhysicsParams {
  double dt = 0.001;                   // [s], physics step; the controller still runs at its dt
  double gravity = 9.81;               // [m/s^2]
  double friction = 1.0;               // wheel-ground Coulomb coefficient
  double rolling_friction = 0.0;       // [m], Bullet's rolling friction of the wheels
  double spinning_friction = 0.0;      // [m], torsional friction of the wheel contacts
  double caster_friction = 0.3;        // coefficient of the caster's contacts
  int solver_iterations = 30;          // constraint solver iterations per step
  double settle_time = 0.2;            // [s], the robot settles on its wheels before t = 0
  std::optional<double> wheel_effort;  // [N m], overrides the URDF's <limit effort>
  Feedback feedback = Feedback::kGroundTruth;
  // When the run stops on a physical fault (BulletPlant::fault()).
  double max_tilt = 1.0471975511965976;  // [rad], 60 deg: past it the robot has flipped
  double max_height_change = 0.05;       // [m], R off its resting height: left the ground
  // [m/s] and [rad/s]: a chassis faster than this has run away. Unset, three times the top
  // rim speed (and spin) that the URDF's wheel velocity limits allow, or 20 m/s (100 rad/s)
  // when they give none.
  std::optional<double> max_speed;
  std::optional<double> max_spin;
};

/// The most physics steps (settling included) one run of a physics plant may take: the
/// longest scenario (1,000,000 controller steps) at the default controller and physics
/// steps, about 15 minutes of Bullet.
inline constexpr std::size_t kMaxPhysicsSteps = 50'000'200;

/// The physics steps a run of `duration` [s] takes, settling included, in floating point so
/// that no step size overflows it.
inline double physics_step_count(const PhysicsParams& physics, double duration) {
  return std::ceil(physics.settle_time / physics.dt) + std::ceil(duration / physics.dt);
}

}  // namespace wmr
