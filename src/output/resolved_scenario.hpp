#pragma once

#include <string>

#include "scenario/scenario.hpp"

namespace wmr {

/// The name of the resolved scenario in every output folder.
inline constexpr const char* kResolvedScenarioName = "scenario.resolved.yaml";

/// The whole validated scenario as YAML, every key spelled out (defaults included, after
/// --set), in the declaration's order, with each field's unit as a comment. Paths (the model,
/// a samples CSV) are absolute, so the file runs from anywhere: `wmr run` on it gives the same
/// run, and the same resolved scenario, again.
std::string resolved_scenario_yaml(const Scenario& scenario);

/// A text as a double-quoted YAML scalar: quotes and backslashes escaped, control characters as
/// \xNN, and bytes that are not UTF-8 as U+FFFD (YAML is UTF-8). What lets user text (a file
/// name) into YAML that wmr reads back, as one scalar whatever it holds.
std::string yaml_quoted(const std::string& text);

}  // namespace wmr
