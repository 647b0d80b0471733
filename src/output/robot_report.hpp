#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.hpp"

namespace wmr {

/// What wmr made of the scenario's robot: the chassis and the links merged into it, the two
/// drive wheels (found or named) with their masses and axle inertias, r and b, the other
/// moving links, the motors' torque limit and where it comes from, the load on a drive wheel
/// at rest and the friction below which it slides under full torque, and the loader's notes.
/// summary.json's "robot" holds it; `wmr inspect` prints robot_report_text.
nlohmann::json robot_report_json(const Scenario& scenario);

/// The same as lines of text, then each plant section's settings as the scenario resolved
/// them (the steps and gains that follow the robot among them).
std::string robot_report_text(const Scenario& scenario);

}  // namespace wmr
