#pragma once

#include <array>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "control/command_stage.hpp"
#include "control/controller.hpp"
#include "control/controller_set.hpp"
#include "control/controllers/carrot_iol.hpp"
#include "control/drive_limits.hpp"
#include "control/gain_limit.hpp"
#include "control/tuning_window.hpp"
#include "core/params.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

// ControllerParamsSet, the closed set of controllers a scenario can run (`controller.type`), is
// written by CMake from src/control/controllers/list.cmake: a controller is its header there
// (its parameter struct with kName, kDoc and fields(), and make_controller(params, context)),
// a source beside it if it needs one, and its line in the list.

namespace detail {
template <class... P>
constexpr std::array<std::string_view, sizeof...(P)> controller_names_of(std::tuple<P...>*) {
  return {P::kName...};
}
}  // namespace detail

/// The controllers' names, in the set's order: carrot_iol, carrot_classic, pure_pursuit, ...
inline constexpr auto kControllerNames =
    detail::controller_names_of(static_cast<ControllerParamsSet*>(nullptr));

// The paper's controller is the default `controller.type`, and its rho is the gap of every
// controller's logged e_l (see command_settings()): it stays first in list.cmake.
static_assert(kControllerNames.front() == CarrotIolParams::kName,
              "carrot_iol must be the first line of src/control/controllers/list.cmake");

namespace detail {
template <class... P>
constexpr bool every_controller_has_a_tuning_window(std::tuple<P...>*) {
  return (requires { P::kTuningWindow; } && ...);
}
}  // namespace detail

// Every controller declares the window its gains are tuned in (control/tuning_window.hpp),
// beside its parameters, so that the comparison can tune a new controller as it does the others.
static_assert(
    detail::every_controller_has_a_tuning_window(static_cast<ControllerParamsSet*>(nullptr)),
    "each controller's parameter struct must declare kTuningWindow "
    "(control/tuning_window.hpp)");

/// The tuning window of the controller `name` (its kTuningWindow); throws std::logic_error for
/// a name that is no controller.
std::vector<TuningAxis> tuning_window(std::string_view name);

/// Whether `name` is a controller of the set.
bool is_controller_name(std::string_view name);

/// Every controller's parameters, so that one scenario can run any of them (`wmr compare`),
/// which one runs, and the command stage after it (control/command_stage.hpp): the wheel-speed
/// limit and the drive's limits. The paper's rho is also the gap of every logged e_l.
struct ControllerSpec {
  std::string type{kControllerNames.front()};
  ControllerParamsSet params;
  // [rad/s], the command stage's wheel-speed limit. Its key stays `controller.max_wheel_speed`,
  // where scenarios have always set it, beside the paper's gains.
  std::optional<double> max_wheel_speed;
  DriveLimits limits;  // between whichever controller runs and the plant

  template <class P>
  P& get() {
    return std::get<P>(params);
  }
  template <class P>
  const P& get() const {
    return std::get<P>(params);
  }
  /// The command stage for the controller, which believes the robot to be `geometry`.
  CommandSettings command_settings(const DiffDriveGeometry& geometry) const {
    return {geometry, get<CarrotIolParams>().rho, max_wheel_speed, limits};
  }

  /// The paper's fields directly, then the wheel-speed limit, each other controller's under its
  /// name. (`type` is declared by the scenario, beside the period and allow_unstable_gains.)
  template <class S, class V>
  static void fields(S& s, V& v) {
    std::apply(
        [&](auto& paper, auto&... others) {
          declare(paper, v);
          v.field(s.max_wheel_speed, {.name = "max_wheel_speed",
                                      .unit = "rad/s",
                                      .doc = "wheel-speed limit of every controller: both wheels "
                                             "scaled by one factor, keeping the curvature; none "
                                             "when absent",
                                      .range = positive()});
          (declare(others, v), ...);
        },
        s.params);
    nested(v, s.limits,
           {.name = "limits",
            .doc = "the drive's velocity, acceleration and jerk limits (as ros2_control's "
                   "diff_drive_controller), applied to every controller's command"});
  }

 private:
  template <class P, class V>
  static void declare(P& params, V& v) {
    using Params = std::remove_const_t<P>;
    if constexpr (requires { Params::kSection; }) {
      Params::fields(params, v);
    } else {
      nested(v, params, {.name = Params::kName, .doc = Params::kDoc});
    }
  }
};

/// The active controller's gains beside the limits the held step puts on them, at controller
/// period `dt` [s] and reference speed `speed` [m/s] (its held_step_limits(), when it declares
/// one; none otherwise).
std::vector<GainLimit> held_step_limits(const ControllerSpec& spec, double dt, double speed);

/// The active controller's error time constants (its time_constants(), when it declares
/// them; none otherwise).
std::vector<TimeConstant> time_constants(const ControllerSpec& spec);

/// The scenario key of `field` of the controller `controller`: "controller.k_l" for the
/// paper's, "controller.pure_pursuit.lookahead" for the others. Throws std::logic_error when
/// the declaration has no such field, so that code naming keys cannot drift from it.
std::string controller_key(std::string_view controller, std::string_view field);

/// The controller that `spec.type` names. Pure pursuit keeps a reference to `trajectory`.
std::unique_ptr<Controller> make_controller(const ControllerSpec& spec,
                                            const DiffDriveGeometry& geometry,
                                            const Trajectory& trajectory);

/// The active controller's gains in one line, from its declaration: its kGainsFormat when it
/// has one ("K = diag(-0.1, -2)"), else every gain field as "name = value", comma-separated.
std::string describe_gains(const ControllerSpec& spec);

/// The active controller's gains by name, each value as describe_gains() writes it (numbers in
/// their shortest exact form, enums by name), in declaration order.
std::vector<std::pair<std::string, std::string>> gain_values(const ControllerSpec& spec);
/// The gains with the controller's name in front, except for the paper's (the default).
std::string describe_controller(const ControllerSpec& spec);

}  // namespace wmr
