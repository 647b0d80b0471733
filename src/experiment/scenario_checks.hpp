#pragma once

#include <string>
#include <vector>

#include "core/stop.hpp"
#include "scenario/scenario.hpp"

namespace wmr {

/// What a valid scenario is likely to get wrong, from what the tool knows before it runs: a
/// gain past the held step's stability limit, a reference faster than the wheel limit lets the
/// robot follow, a controller period that leaves fewer than kFewestSteps steps, a run shorter
/// than kSettlingTimeConstants of the controller's slowest error time constant, a heading over
/// 2 pi (degrees given for radians?), a drive wheel that carries less than kLightestWheelShare
/// of the weight, and, where frames are drawn, the visual meshes they draw as collision shapes.
/// Each is one sentence that names its key; none stops the run. `wmr run`, `validate` and `compare`
/// print them, a sweep counts the runs that have any, and summary.json lists them. It scans the
/// reference once (at most kMaxSteps samples), checking `stop`.
std::vector<std::string> scenario_warnings(const Scenario& scenario, const StopToken& stop = {});

inline constexpr double kFewestSteps = 20;
inline constexpr double kSettlingTimeConstants = 3;
inline constexpr double kLightestWheelShare = 0.05;

}  // namespace wmr
