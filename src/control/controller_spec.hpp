#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/carrot_iol.hpp"
#include "control/classic.hpp"
#include "control/controller.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// The controllers a scenario can run (`controller.type`).
enum class ControllerType { kCarrotIol, kCarrotClassic, kPurePursuit, kPointOffsetIol, kKanayama };

/// All types, in the order above.
const std::vector<ControllerType>& controller_types();
/// The name written in a scenario: carrot_iol, carrot_classic, pure_pursuit, ...
const char* controller_type_name(ControllerType type);
/// The type of that name, or nothing.
std::optional<ControllerType> parse_controller_type(std::string_view name);

/// Every controller's parameters, so that one scenario can run any of them (`wmr compare`).
/// The paper's parameters hold what all controllers share: the period dt, the gap rho of the
/// logged e_l, and the wheel-speed limit.
struct ControllerSpec {
  ControllerType type = ControllerType::kCarrotIol;
  CarrotIolParams carrot_iol;
  CarrotClassicParams carrot_classic;
  PurePursuitParams pure_pursuit;
  PointOffsetIolParams point_offset_iol;
  KanayamaParams kanayama;

  SharedControl shared() const { return {carrot_iol.rho, carrot_iol.max_wheel_speed}; }
};

/// The controller of `spec.type`. Pure pursuit keeps a reference to `trajectory`.
std::unique_ptr<Controller> make_controller(const ControllerSpec& spec,
                                            const DiffDriveGeometry& geometry,
                                            const Trajectory& trajectory);

/// The active controller's gains in one line: "K = diag(-0.1, -2)", "L = 0.3 m, ...".
std::string describe_gains(const ControllerSpec& spec);
/// The gains with the controller's name in front, except for the paper's (the default).
std::string describe_controller(const ControllerSpec& spec);

}  // namespace wmr
