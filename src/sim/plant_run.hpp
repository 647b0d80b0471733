#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/metrics.hpp"
#include "sim/run_log.hpp"

namespace wmr {

/// One check of a physics step: how far a run at half of `step` moved the run at `step`.
struct StepHalfCheck {
  double step = 0.0;              // [s]
  double rms_position_gap = 0.0;  // [m], over the whole run
  double max_position_gap = 0.0;  // [m]
};

/// What physics.step_refinement did with a plant's default step
/// (experiment/step_refinement.hpp): the steps it tried, coarsest first, and the one it kept.
struct StepRefinementRecord {
  std::string step_key;               // "physics.dt", "mujoco.timestep"
  double default_step = 0.0;          // [s], as the scenario resolved it
  double step = 0.0;                  // [s], the kept run's
  double tolerance = 0.0;             // [m], physics.step_tolerance
  std::vector<StepHalfCheck> checks;  // one per step checked, coarsest first
  bool converged = false;             // the kept run's half-step run moved it within tolerance
  std::string stopped;                // why refining stopped unconverged; empty when converged
  bool refined() const { return step < default_step; }
  /// The kept run was checked at half its step: the last check is its own. Not so where a
  /// finer run stopped early or would pass the budget before the kept one was checked.
  bool checked() const { return !checks.empty() && checks.back().step == step; }
};

/// One plant's run of a scenario, with what the outputs need.
struct PlantRun {
  std::string engine;    // the physics engine and its version ("Bullet 3.24"); empty for none
  bool physics = false;  // the plant steps a physics engine (PlantEntry::physics)
  RunLog log;
  std::vector<double> cross_track;  // [m], one per row
  RunMetrics metrics;
  std::vector<ChannelSummary> channels;  // the plant's extra channels
  std::vector<std::string> warnings;     // physics_warnings(): where the run left its assumptions
  // Set where physics.step_refinement checked the plant's default step.
  std::optional<StepRefinementRecord> refinement;

  /// The summary of the extra channel called `name`, or null if the plant has none.
  const ChannelSummary* channel(std::string_view name) const;
};

/// How far two plants' runs of one scenario are apart, row by row (at equal t_k).
struct PlantGap {
  std::vector<double> t;         // [s]
  std::vector<double> position;  // [m], distance between the two poses of R
  std::vector<double> heading;   // [rad], wrapped difference of the headings
  double transient = 0.0;        // [s], rows before it are left out of the *_settled figures
  std::vector<MetricField> fields() const;
};

/// The gap of `b` from `a` over their common rows.
PlantGap compare_runs(const PlantRun& a, const PlantRun& b, double transient);

/// The gap between two of a run's plants, `b` from `a`, by their places in ScenarioRun::plants.
struct PlantPair {
  std::size_t a = 0;
  std::size_t b = 0;  // a < b
  PlantGap gap;
};

/// How far a physics plant's run moves when its physics step is halved (`wmr run
/// --check-steps`): a run that moves more than the tolerance is an artifact of its step.
struct StepCheck {
  std::string plant;
  std::string step_key;           // the scenario key of the plant's step ("physics.dt")
  double step = 0.0;              // [s], the run's
  double rms_position_gap = 0.0;  // [m], between the run and the half-step run, whole run
  double max_position_gap = 0.0;  // [m]
  double tolerance = 0.0;         // [m], physics.step_tolerance: over it, the step is not converged

  /// Where the half-step run was made, as the messages say it: "at half its step
  /// (mujoco.timestep = 0.00125 s)", the half step to 4 significant digits.
  std::string half_step_setting() const;
};

/// All the plants' runs of one scenario and the gap of every pair of them.
struct ScenarioRun {
  std::vector<PlantRun> plants;
  /// What the scenario is likely to get wrong, found before the run (scenario_checks.hpp).
  std::vector<std::string> warnings;
  /// Every pair of plants, in the plants' order: (0, 1), (0, 2), ..., (1, 2), ...; with the
  /// three plants kinematic-bullet, kinematic-mujoco, bullet-mujoco.
  std::vector<PlantPair> pairs;
  std::vector<StepCheck> step_checks;  // one per physics plant, when asked for
  bool checked_steps = false;          // check_steps ran (with or without a physics plant)
  bool failed() const;
  /// The first pair's gap (plants 0 and 1), or null with fewer than two plants.
  const PlantGap* gap() const;
  /// The gap of the plant called `b` from the one called `a` (a before b), or null.
  const PlantGap* gap_between(std::string_view a, std::string_view b) const;
  /// The pair's plant names joined by `separator` ("kinematic_bullet" with '_').
  std::string pair_name(const PlantPair& pair, char separator) const;
};

/// The gap of every pair of `plants`, in their order (see ScenarioRun::pairs).
std::vector<PlantPair> compare_all(const std::vector<PlantRun>& plants, double transient);

}  // namespace wmr
