#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/stop.hpp"
#include "core/text.hpp"
#include "scenario/scenario.hpp"

namespace wmr {

/// Splits `KEY=VALUE`. Throws InputError on a missing '=' or an empty key.
Override parse_override(std::string_view assignment);

/// Where a scenario named `file` is: `file` itself when it is absolute or exists from the
/// working folder, else one of wmr's shipped scenarios (`mixed.yaml` or `scenarios/mixed.yaml`
/// in data_dir()) when there is one of that name, else `file`, for the error to name.
std::filesystem::path find_scenario(const std::filesystem::path& file);

/// The text of the scenario file `file` (as found), refused (InputError) past a size a
/// scenario never needs.
std::string read_scenario_text(const std::filesystem::path& file);

/// Reads, overrides and validates a scenario file (found by find_scenario). Throws InputError
/// with a message of the form `file:line:col: key: problem`.
Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<Override>& overrides = {}, const StopToken& stop = {});

/// The same for YAML text already in memory. `display_name` names it in messages and gives
/// the default scenario name; relative paths in it resolve from `base_dir`.
Scenario parse_scenario(std::string_view yaml_text, const std::string& display_name,
                        const std::filesystem::path& base_dir,
                        const std::vector<Override>& overrides = {}, const StopToken& stop = {});

/// [N m], the torque limit of the scenario's drive motors: physics.wheel_effort, or the
/// URDF's effort of the left drive joint.
double drive_wheel_effort(const Scenario& scenario);

/// The wheel friction below which the scenario's drive wheels, loaded as at rest, slide under
/// their motors' full torque (grip_limit_friction). Throws std::logic_error for a robot with no
/// contact behind its axle.
double wheels_grip_limit(const Scenario& scenario);

}  // namespace wmr
