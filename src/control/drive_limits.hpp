#pragma once

#include <optional>
#include <string_view>

#include "core/params.hpp"
#include "core/types.hpp"

namespace wmr {

/// The limits of one axis of the drive (the linear speed of R, or the yaw rate), with the
/// meaning of ros2_control's diff_drive_controller. An absent limit does not limit.
struct AxisLimits {
  std::optional<double> max_velocity;      // [m/s] or [rad/s], either way
  std::optional<double> max_acceleration;  // [m/s^2] or [rad/s^2], while the speed grows
  std::optional<double> max_deceleration;  // [m/s^2] or [rad/s^2], while it shrinks (> 0)
  std::optional<double> max_jerk;          // [m/s^3] or [rad/s^3], while the speed grows only

  bool any() const { return max_velocity || max_acceleration || max_deceleration || max_jerk; }

  /// The four fields, in `unit` (m or rad) per second to the first, second and third power.
  template <class S, class V>
  static void declare(S& s, V& v, std::string_view velocity_unit,
                      std::string_view acceleration_unit, std::string_view jerk_unit) {
    v.field(s.max_velocity, {.name = "max_velocity",
                             .unit = velocity_unit,
                             .doc = "largest speed either way",
                             .range = positive(),
                             .default_text = "none"});
    v.field(s.max_acceleration, {.name = "max_acceleration",
                                 .unit = acceleration_unit,
                                 .doc = "largest rate of change while the speed grows",
                                 .range = positive(),
                                 .default_text = "none"});
    v.field(s.max_deceleration, {.name = "max_deceleration",
                                 .unit = acceleration_unit,
                                 .doc = "largest rate of change while the speed shrinks",
                                 .range = positive(),
                                 .default_text = "none"});
    v.field(s.max_jerk, {.name = "max_jerk",
                         .unit = jerk_unit,
                         .doc = "largest change of the acceleration while the speed grows; "
                                "braking is never held back by it",
                         .range = positive(),
                         .default_text = "none"});
  }
};

/// The drive's limits (`controller.limits`), put between every controller and every plant,
/// as a real drive's velocity smoother is.
struct DriveLimits {
  AxisLimits linear;   // the speed v of R
  AxisLimits angular;  // the yaw rate omega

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

/// Limits one axis's command, step by step. It remembers the commands it let through, not the
/// ones it was asked for, so that a limited step is the base of the next.
class AxisLimiter {
 public:
  explicit AxisLimiter(const AxisLimits& limits) : limits_(limits) {}

  /// Back to rest: the last two commands were 0.
  void reset() { previous_ = before_previous_ = 0.0; }

  /// The command nearest `desired` that the limits allow after the previous ones, one
  /// controller period `dt` [s] later.
  double limit(double desired, double dt);

 private:
  double reverse(double target, double dt) const;  // toward a target across zero
  double follow(double target, double dt) const;   // toward a target on the same side

  AxisLimits limits_;
  double previous_ = 0.0;         // the command let through one period ago
  double before_previous_ = 0.0;  // ... and two periods ago
};

}  // namespace wmr
