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

}  // namespace wmr
