#include "experiment/scenario_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "control/controller_spec.hpp"
#include "core/format.hpp"
#include "model/static_load.hpp"
#include "plant/motor_params.hpp"
#include "plant/plant_steps.hpp"
#include "sim/simulation.hpp"

namespace wmr {

namespace {

// [m/s], the reference's largest speed at the controller's instants: what the loop sees. The
// scenario is validated, so its step count is bounded (kMaxSteps); a stop ends the scan.
double fastest_reference(const Scenario& scenario, const StopToken& stop) {
  const auto trajectory = make_trajectory(scenario.trajectory);
  const std::size_t steps = step_count(scenario.timing);
  double fastest = 0.0;
  for (std::size_t k = 0; k <= steps; ++k) {
    if (k % 4096 == 0) stop.throw_if_stopped();
    const double t = static_cast<double>(k) * scenario.timing.dt;
    fastest = std::max(fastest, trajectory->at(t).velocity.norm());
  }
  return fastest;
}

void check_gains(const Scenario& scenario, double speed, std::vector<std::string>& out) {
  const double dt = scenario.timing.dt;
  for (const GainLimit& gain : held_step_limits(scenario.controller, dt, speed)) {
    if (!gain.past()) continue;
    out.push_back(controller_key(scenario.controller.type, gain.name) + " = " +
                  format_number(gain.value) + " is past the held step's stability limit " +
                  format_significant(gain.limit, 3) + " (" + std::string(gain.rule) +
                  "; dt = " + format_number(dt) + " s, V = " + format_significant(speed, 3) +
                  " m/s): near the reference its error alternates in sign and grows");
  }
}

void check_wheel_limit(const Scenario& scenario, double speed, std::vector<std::string>& out) {
  const auto& limit = scenario.controller.max_wheel_speed;
  if (!limit) return;
  const double top_speed = *limit * scenario.controller_geometry.wheel_radius;  // [m/s]
  if (speed > top_speed) {
    out.push_back("the reference reaches " + format_significant(speed, 3) +
                  " m/s, faster than controller.max_wheel_speed lets the robot drive (" +
                  format_significant(top_speed, 3) + " m/s straight ahead): it will fall behind");
  }
}

void check_steps(const Scenario& scenario, std::vector<std::string>& out) {
  const std::size_t steps = step_count(scenario.timing);
  if (static_cast<double>(steps) < kFewestSteps) {
    out.push_back("controller.dt = " + format_number(scenario.timing.dt) + " s leaves " +
                  std::to_string(steps) + " controller steps in the " +
                  format_number(scenario.timing.duration) + " s run (fewer than " +
                  format_number(kFewestSteps) + ")");
  }
}

// Three time constants take an error to 5 % of its start: a shorter run ends in its transient.
void check_duration(const Scenario& scenario, std::vector<std::string>& out) {
  const std::vector<TimeConstant> constants = time_constants(scenario.controller);
  const auto slowest = std::max_element(
      constants.begin(), constants.end(),
      [](const TimeConstant& a, const TimeConstant& b) { return a.seconds < b.seconds; });
  if (slowest == constants.end() || !std::isfinite(slowest->seconds)) return;
  if (scenario.timing.duration < kSettlingTimeConstants * slowest->seconds) {
    out.push_back("duration = " + format_number(scenario.timing.duration) +
                  " s is shorter than three time constants of " +
                  controller_key(scenario.controller.type, slowest->gain) +
                  " (1/|gain| = " + format_significant(slowest->seconds, 3) +
                  " s): the run ends before its errors can settle");
  }
}

void check_heading(const Scenario& scenario, std::vector<std::string>& out) {
  const double heading = scenario.initial_pose.theta;
  if (std::abs(heading) > 2.0 * std::numbers::pi) {
    out.push_back("initial_pose's heading " + format_number(heading) +
                  " is more than 2 pi: headings are in radians (degrees given?)");
  }
}

void check_wheel_load(const Scenario& scenario, std::vector<std::string>& out) {
  if (!scenario.model || !(scenario.physics.gravity > 0.0)) return;
  const RobotDescription& robot = *scenario.model;
  const double weight = robot.total_mass() * scenario.physics.gravity;  // [N]
  double load = 0.0;
  try {
    load = static_drive_wheel_load(robot, scenario.physics.gravity);
  } catch (const std::logic_error&) {
    return;  // the robot would tip: no prediction; the plants' own checks remain
  }
  if (weight > 0.0 && load < kLightestWheelShare * weight) {
    out.push_back("the lighter-loaded drive wheel carries " +
                  format_decimal(100.0 * load / weight, 1) +
                  " % of the robot's weight at rest (less than " +
                  format_number(100.0 * kLightestWheelShare) +
                  " %): on the physics plants it will slip; check the caster and the masses "
                  "of robot.model");
  }
}

// Where rigid statics leave the wheels' load open, the engines' contact models fill it in, each
// its own way; the comparison between them then measures that, not the robot.
void check_drive_share(const Scenario& scenario, std::vector<std::string>& out) {
  if (!scenario.model) return;
  std::size_t supports = 0;
  try {
    supports = indeterminate_drive_supports(*scenario.model);
  } catch (const std::logic_error&) {
    return;  // no prediction: the checks above and the plants say so
  }
  if (supports == 0) return;
  out.push_back("robot.model stands on " + std::to_string(supports) +
                " points at one height, and the balance of forces and moments does not fix how "
                "much of its weight the drive wheels carry: each physics engine's contact model "
                "decides it (Bullet's, with physics.contact_sink > 0, as on equal springs), and "
                "with it the wheels' grip; where "
                "the engines part, this may be why (docs/your-robot.md)");
}

// Both engines take a DC motor's torque range at the wheel speed of each step's start: the line's
// slope (stall / no-load) acts as an explicit damping, whose step x slope / J must stay under 1
// for the torque not to alternate from step to step (J the inertia it drives), and under 2 to
// be stable. A sliding wheel drives only its own inertia and rotor.
void check_dc_line(const Scenario& scenario, std::vector<std::string>& out) {
  const MotorParams& motor = scenario.physics.motor;
  if (!scenario.model || !motor.dc_motor()) return;
  double step = scenario.physics.dt;  // [s], the largest engine step
  for_each_stepped_plant(scenario.plants,
                         [&](const auto& settings) { step = std::max(step, settings.step()); });
  const double slope = *motor.stall_torque / *motor.no_load_speed;  // [N m s/rad]
  const double sliding = step * slope / free_wheel_inertia(*scenario.model, motor);
  const double gripping = step * slope / gripping_inertia(*scenario.model, motor);
  if (!(sliding >= 1.0)) return;
  out.push_back("physics.motor's DC line (slope " + format_significant(slope, 3) +
                " N m s/rad) is taken at each " + format_significant(1e3 * step, 3) +
                " ms step's start: step x slope / J is " + format_significant(gripping, 3) +
                " on a gripping wheel and " + format_significant(sliding, 3) +
                " on a sliding one, where over 1 the torque alternates from step to step and "
                "over 2 it grows; a shorter step keeps it under 1");
}

// As in ROS, a braking, reverse or falling-jerk limit acts only beside the max_* of its family;
// given alone it limits nothing, which a user porting a ROS configuration may not expect.
void check_drive_limits(const Scenario& scenario, std::vector<std::string>& out) {
  const auto check_axis = [&](const AxisLimits& axis, const std::string& name) {
    // Each limit that needs a max_*, with that max_*; the keys given are named.
    struct Dependent {
      const std::optional<double>& limit;
      const char* key;
      const std::optional<double>& needs;
      const char* needed_key;
    };
    const Dependent dependents[] = {
        {axis.max_deceleration, "max_deceleration", axis.max_acceleration, "max_acceleration"},
        {axis.max_acceleration_reverse, "max_acceleration_reverse", axis.max_acceleration,
         "max_acceleration"},
        {axis.max_deceleration_reverse, "max_deceleration_reverse", axis.max_acceleration,
         "max_acceleration"},
        {axis.min_velocity, "min_velocity", axis.max_velocity, "max_velocity"},
        {axis.min_jerk, "min_jerk", axis.max_jerk, "max_jerk"}};
    for (const Dependent& d : dependents) {
      if (d.limit && !d.needs) {
        out.push_back("controller.limits." + name + "." + d.key + " acts only with " +
                      d.needed_key + ", as in ROS's limiter, and limits nothing without it");
      }
    }
  };
  check_axis(scenario.controller.limits.linear, "linear");
  check_axis(scenario.controller.limits.angular, "angular");
}

}  // namespace

std::vector<std::string> scenario_warnings(const Scenario& scenario, const StopToken& stop) {
  std::vector<std::string> out;
  const double speed = fastest_reference(scenario, stop);
  check_gains(scenario, speed, out);
  check_wheel_limit(scenario, speed, out);
  check_steps(scenario, out);
  check_duration(scenario, out);
  check_heading(scenario, out);
  check_wheel_load(scenario, out);
  check_drive_share(scenario, out);
  check_drive_limits(scenario, out);
  check_dc_line(scenario, out);
  // What the frames cannot draw as described, said once, where frames are drawn.
  if (scenario.render.enabled && scenario.model) {
    for (const std::string& note : scenario.model->drawing_notes) out.push_back(note);
  }
  return out;
}

}  // namespace wmr
