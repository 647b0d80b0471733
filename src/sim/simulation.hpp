#pragma once

#include <cstddef>

#include "control/controller.hpp"
#include "plant/plant.hpp"
#include "sim/run_log.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// The fixed-step timing of a run.
struct SimulationTiming {
  double duration = 40.0;  // [s]
  double dt = 0.05;        // [s], the controller period
};

/// N in the discrete-time contract: rows are at t_k = k dt for k = 0..N.
std::size_t step_count(const SimulationTiming& timing);

/// Runs the closed loop of the discrete-time contract. At each t_k = k dt, k = 0..N: measure
/// the pose, evaluate the reference at t_k, compute and limit the wheel speeds, log the row,
/// then (for k < N) hold the wheel speeds and advance the plant by dt.
///
/// The controller is reset first. A non-finite pose or command stops the run at that step; the log
/// keeps the rows before it and records the failure. With `record_snapshots`, the log also keeps
/// the robot's configuration at every row.
RunLog simulate(const Trajectory& trajectory, Controller& controller, Plant& plant,
                const Pose2& initial_pose, const SimulationTiming& timing,
                bool record_snapshots = false);

}  // namespace wmr
