#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "control/command_stage.hpp"
#include "control/controller.hpp"
#include "core/progress.hpp"
#include "core/stop.hpp"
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

/// Receives the rows of a run one by one, as the loop makes them.
class RowSink {
 public:
  virtual ~RowSink() = default;
  /// `extras` holds the plant's extra channels for this row; `plant` is in the row's state.
  virtual void row(const LogRow& row, std::span<const double> extras, const Plant& plant) = 0;
};

/// The loop of simulate() without the log: every row goes to `sink` and nothing is kept, so
/// memory stays flat however long the run. Returns why the run stopped early, if it did.
std::optional<std::string> run_loop(const Trajectory& trajectory, Controller& controller,
                                    const CommandSettings& command, Plant& plant,
                                    const Pose2& initial_pose, const SimulationTiming& timing,
                                    RowSink& sink, const StopToken& stop = {},
                                    const Progress& progress = {});

/// Runs the closed loop of the discrete-time contract. At each t_k = k dt, k = 0..N: measure
/// the pose, evaluate the reference at t_k, let the controller decide and the command stage set
/// up by `command` limit its decision, log the row, then (for k < N) hold the wheel speeds and
/// advance the plant by dt.
///
/// The controller and the stage are reset first. A non-finite pose or command stops the run at that
/// step; the log keeps the rows before it and records the failure. With `record_snapshots`, the log
/// also keeps the robot's configuration at every row. Before each step it checks `stop`, and throws
/// Interrupted when a stop was asked for. Each step advances `progress` by one.
RunLog simulate(const Trajectory& trajectory, Controller& controller,
                const CommandSettings& command, Plant& plant, const Pose2& initial_pose,
                const SimulationTiming& timing, bool record_snapshots = false,
                const StopToken& stop = {}, const Progress& progress = {});

}  // namespace wmr
