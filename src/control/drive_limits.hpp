#pragma once

#include <optional>
#include <string_view>

#include "core/params.hpp"
#include "core/types.hpp"

namespace wmr {

/// The limits of one axis of the drive (the linear speed of R, or the yaw rate), with the
/// meaning of ros2_controllers' diff_drive_controller (its SpeedLimiter, which is
/// control_toolbox's RateLimiter; docs/physics.md says which versions). The names are ROS's;
/// every value here is a magnitude (> 0, or >= 0 for min_velocity), where ROS gives
/// min_velocity, max_deceleration, max_acceleration_reverse and min_jerk as negative numbers.
/// An absent limit takes ROS's default; as in ROS, the reverse and braking limits act only
/// beside their max_velocity, max_acceleration or max_jerk.
struct AxisLimits {
  // Velocities in [m/s] or [rad/s], accelerations in [m/s^2] or [rad/s^2], jerks in
  // [m/s^3] or [rad/s^3], all magnitudes; "ROS: -" marks those ROS gives negative.
  // "Positive" is forwards for the speed of R and counterclockwise for the yaw rate.
  std::optional<double> max_velocity = {};              // positive
  std::optional<double> min_velocity = {};              // negative (ROS: -)
  std::optional<double> max_acceleration = {};          // speeding up positive, from rest too
  std::optional<double> max_deceleration = {};          // slowing down from positive (ROS: -)
  std::optional<double> max_acceleration_reverse = {};  // speeding up negative (ROS: -)
  std::optional<double> max_deceleration_reverse = {};  // slowing down from negative
  std::optional<double> max_jerk = {};                  // the acceleration's rise
  std::optional<double> min_jerk = {};                  // its fall (ROS: -)

  bool any() const {
    return max_velocity || min_velocity || max_acceleration || max_deceleration ||
           max_acceleration_reverse || max_deceleration_reverse || max_jerk || min_jerk;
  }

  /// The eight fields, in `unit` (m or rad) per second to the first, second and third power.
  template <class S, class V>
  static void declare(S& s, V& v, std::string_view velocity_unit,
                      std::string_view acceleration_unit, std::string_view jerk_unit) {
    v.field(
        s.max_velocity,
        {.name = "max_velocity",
         .unit = velocity_unit,
         .doc = "largest speed in the positive direction (forwards, counterclockwise), and in the "
                "negative one without min_velocity",
         .range = positive(),
         .default_text = "none"});
    v.field(s.min_velocity,
            {.name = "min_velocity",
             .unit = velocity_unit,
             .doc = "largest speed in the negative direction, as a magnitude (ROS "
                    "gives it negative); 0 forbids that direction; acts only with max_velocity",
             .range = non_negative(),
             .default_text = "as max_velocity"});
    v.field(s.max_acceleration,
            {.name = "max_acceleration",
             .unit = acceleration_unit,
             .doc = "largest rate of speeding up in the positive direction, from rest too; "
                    "without it no acceleration limit acts",
             .range = positive(),
             .default_text = "none"});
    v.field(s.max_deceleration,
            {.name = "max_deceleration",
             .unit = acceleration_unit,
             .doc = "largest rate of slowing down while moving in the positive direction, as a "
                    "magnitude (ROS gives it negative); acts only with max_acceleration",
             .range = positive(),
             .default_text = "as max_acceleration_reverse"});
    v.field(s.max_acceleration_reverse,
            {.name = "max_acceleration_reverse",
             .unit = acceleration_unit,
             .doc = "largest rate of speeding up in the negative direction, from rest too, as a "
                    "magnitude (ROS gives it negative); acts only with max_acceleration",
             .range = positive(),
             .default_text = "as max_acceleration"});
    v.field(s.max_deceleration_reverse,
            {.name = "max_deceleration_reverse",
             .unit = acceleration_unit,
             .doc = "largest rate of slowing down while moving in the negative direction; acts "
                    "only with max_acceleration",
             .range = positive(),
             .default_text = "as max_acceleration"});
    v.field(s.max_jerk, {.name = "max_jerk",
                         .unit = jerk_unit,
                         .doc = "largest rise of the acceleration, applied only while the "
                                "acceleration moves away from zero or changes sign",
                         .range = positive(),
                         .default_text = "none"});
    v.field(s.min_jerk, {.name = "min_jerk",
                         .unit = jerk_unit,
                         .doc = "largest fall of the acceleration, as a magnitude (ROS gives it "
                                "negative), applied as max_jerk is; acts only with max_jerk",
                         .range = positive(),
                         .default_text = "as max_jerk"});
  }
};

/// The drive's limits (`controller.limits`), put between every controller and every plant,
/// as diff_drive_controller's limiter is between cmd_vel and the wheels.
struct DriveLimits {
  AxisLimits linear;   // the speed v of R (ROS: linear.x)
  AxisLimits angular;  // the yaw rate omega (ROS: angular.z)

  bool any() const { return linear.any() || angular.any(); }

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.section({.name = "linear", .doc = "limits of the speed of R"},
              [&](auto& sub) { AxisLimits::declare(s.linear, sub, "m/s", "m/s^2", "m/s^3"); });
    v.section({.name = "angular", .doc = "limits of the yaw rate"}, [&](auto& sub) {
      AxisLimits::declare(s.angular, sub, "rad/s", "rad/s^2", "rad/s^3");
    });
  }
};

/// Limits one axis's command, step by step, as ROS's limiter does: first the jerk, then the
/// acceleration, then the velocity, each on what the one before let through. It remembers the
/// commands it let through, not the ones it was asked for, so that a limited step is the base
/// of the next (diff_drive_controller keeps the last two limited commands the same way).
class AxisLimiter {
 public:
  explicit AxisLimiter(const AxisLimits& limits);

  /// Back to rest: the last two commands were 0.
  void reset() { previous_ = before_previous_ = 0.0; }

  /// The command nearest `desired` that the limits allow after the previous ones, one
  /// controller period `dt` [s] later.
  double limit(double desired, double dt);

 private:
  double limit_jerk(double command, double dt) const;
  double limit_acceleration(double command, double dt) const;
  double limit_velocity(double command) const;

  AxisLimits limits_;             // with ROS's defaults filled in where a max_* is given
  double previous_ = 0.0;         // the command let through one period ago
  double before_previous_ = 0.0;  // ... and two periods ago
};

}  // namespace wmr
