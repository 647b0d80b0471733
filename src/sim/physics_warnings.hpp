#pragma once

#include <string>
#include <vector>

#include "sim/plant_run.hpp"

namespace wmr {

/// When a run departs from what the controller assumes (wheels that roll without slipping,
/// motors that give the speed asked for, a robot near its path), enough to doubt its figures.
/// A warning never changes a run's status or exit code; docs/outputs.md lists these.
struct PhysicsWarningThresholds {
  // Mean wheel slip (the larger of |slip_r| and |slip_l|, per row) over the mean chassis
  // speed; the speed is floored at kSlipSpeedFloor so that a robot at rest is not divided by 0.
  double slip_share = 0.2;
  // Mean share of each period's physics steps in which a motor was at its torque limit.
  double saturation_share = 0.5;
  // A slide: a drive wheel whose slip stays over slide_speed [m/s] for slide_time [s] or
  // longer, row after row. The mean above misses a slide in one corner of a long run; a slip
  // that lasts one row (the mixed path's sharpest corner: 0.17 m/s for 0.05 s) is not one.
  double slide_speed = 0.05;
  double slide_time = 0.25;
  // [m], largest distance from R to the reference path after the transient.
  double off_path = 0.5;
};

inline constexpr double kSlipSpeedFloor = 0.01;  // [m/s]

/// The warnings of one plant's run, each one sentence naming the figure and its threshold; none
/// for a run within them. Slides get one warning in all: the longest, when and how much. Slip and
/// saturation are read from the physics channels, so a plant without them (the kinematic one) can
/// only be off its path.
std::vector<std::string> physics_warnings(const PlantRun& run,
                                          const PhysicsWarningThresholds& thresholds = {});

}  // namespace wmr
