#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "control/controller_spec.hpp"
#include "experiment/run.hpp"
#include "scenario/scenario.hpp"

namespace wmr {

/// One controller's runs of a scenario in a comparison.
struct ControllerRun {
  std::string type;   // the controller's name
  Scenario scenario;  // the base scenario with controller.type set to `type`
  ScenarioRun run;
};

/// One row of the comparison table: one controller on one plant.
struct CompareRow {
  std::string controller;
  std::string plant;
  std::string gains;       // describe_gains() of the controller
  std::string gains_json;  // the controller's gains as a JSON object, for machines
  bool failed = false;
  double rms_cross_track = 0.0;          // [m], to the geometric path
  double max_cross_track = 0.0;          // [m], the whole run: often the start offset
  double max_cross_track_settled = 0.0;  // [m], after the transient
  double rms_cross_track_settled = 0.0;  // [m], after the transient
  // [m], RMS of |R - r(t)| after the transient: how far the robot is from where the schedule
  // puts the reference. The carrot controllers hold rho of it by design; point-offset IOL
  // about b_offset.
  double rms_distance_settled = 0.0;
  double peak_wheel_speed = 0.0;  // [rad/s]
  double limited_fraction = 0.0;  // share of steps where the wheel-speed limit acted
  double max_slip = 0.0;          // [m/s], largest wheel slip; NaN on a plant without wheels
};

/// The controllers that a --controllers list names, in the order given, without repeats.
/// Throws InputError on an unknown name or an empty list.
std::vector<std::string> parse_controller_list(const std::vector<std::string>& names);

/// Runs `base` once per controller type on each plant; each controller step advances
/// `progress` by one.
std::vector<ControllerRun> run_comparison(const Scenario& base,
                                          const std::vector<std::string>& types,
                                          const std::vector<std::string>& plants,
                                          const StopToken& stop = {},
                                          const Progress& progress = {});

/// The table: for each controller, one row per plant.
std::vector<CompareRow> compare_rows(const std::vector<ControllerRun>& runs);

std::string compare_csv(const std::vector<CompareRow>& rows);
/// A Markdown table with lengths in mm.
std::string compare_markdown(const std::vector<CompareRow>& rows);

/// Writes one subfolder per controller (its run files), compare.csv and compare.md into `dir`.
/// Returns the table's rows.
std::vector<CompareRow> write_comparison_files(const std::filesystem::path& dir,
                                               const std::vector<ControllerRun>& runs,
                                               const StopToken& stop = {});

}  // namespace wmr
