#pragma once

#include <string>
#include <utility>
#include <vector>

#include "scenario/load.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace wmr {

/// What run, sweep, compare and validate share on the command line: the scenario, its --set
/// overrides, the output folder, the plants and the frame shorthands.
struct CommonArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string out;
  std::vector<std::string> plants{"all"};
  bool quiet = false;
  bool no_plots = false;
  std::string plots;         // --plots png,pdf,svg: a shorthand for the scenario's plots section
  bool check_steps = false;  // run only: each physics plant again at half its step
  // Frame options; each is a shorthand for a --set of the scenario's render section.
  bool render = false;  // --render or --frames: PNG frames
  std::string camera;
  std::string fps;
  bool video = false;
  bool gif = false;
  std::string speed;
};

/// The scenario overrides the arguments give: each --set, then the frame options' shorthands.
std::vector<Override> overrides_of(const CommonArgs& args);

/// `--plots png,pdf,svg` as each format and whether it is drawn. Throws InputError for an
/// empty, unknown or repeated format.
std::vector<std::pair<std::string, bool>> plot_formats_of(const std::string& list);

/// The plants --plant names (experiment/run.hpp, parse_plant_names).
std::vector<std::string> plants_of(const CommonArgs& args);

/// Adds the scenario file and --set to `command`.
void add_scenario_options(CLI::App& command, CommonArgs& args);

/// Adds --plant to `command`.
void add_plant_option(CLI::App& command, CommonArgs& args);

/// Adds --plots to `command`.
void add_plot_formats_option(CLI::App& command, CommonArgs& args);

/// Refuses `--out ""`: a mistake, not a request for the default folder.
void check_out(const CLI::App& command, const CommonArgs& args);

}  // namespace wmr
