#include "apps/command_args.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>

#include "core/error.hpp"
#include "core/text.hpp"
#include "experiment/run.hpp"

namespace wmr {

std::vector<Override> overrides_of(const CommonArgs& args) {
  std::vector<Override> overrides;
  for (const std::string& s : args.sets) overrides.push_back(parse_override(s));
  if (args.render) {
    overrides.push_back({"render.enabled", "true"});
    overrides.push_back({"render.png", "true"});
  }
  if (!args.camera.empty()) overrides.push_back({"render.camera", args.camera});
  if (!args.fps.empty()) overrides.push_back({"render.fps", args.fps});
  if (args.video || args.gif) {
    overrides.push_back({"render.video", "true"});
    // A video alone needs no PNG per frame.
    if (!args.render) overrides.push_back({"render.png", "false"});
  }
  if (args.gif) overrides.push_back({"render.video_format", "gif"});
  if (!args.speed.empty()) overrides.push_back({"render.speed", args.speed});
  if (!args.plots.empty()) {
    for (const auto& [format, wanted] : plot_formats_of(args.plots)) {
      overrides.push_back({"plots." + format, wanted ? "true" : "false", "--plots"});
    }
  }
  return overrides;
}

std::vector<std::pair<std::string, bool>> plot_formats_of(const std::string& list) {
  std::vector<std::pair<std::string, bool>> formats{{"png", false}, {"pdf", false}, {"svg", false}};
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma - start);
    const auto known = std::find_if(formats.begin(), formats.end(),
                                    [&](const auto& f) { return f.first == item; });
    if (known == formats.end()) {
      throw InputError("--plots: \"" + shown(item) +
                       "\" is not a format; give png, pdf or svg, "
                       "comma-separated");
    }
    if (known->second) throw InputError("--plots: " + item + " is given twice");
    known->second = true;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return formats;
}

std::vector<std::string> plants_of(const CommonArgs& args) {
  return parse_plant_names(args.plants);
}

void add_scenario_options(CLI::App& command, CommonArgs& args) {
  command.add_option("scenario", args.scenario, "Scenario file (YAML)")
      ->required()
      ->type_name("FILE");
  command.add_option("--set", args.sets, "Override a scenario key, e.g. controller.k_theta=-35")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

void add_plant_option(CLI::App& command, CommonArgs& args) {
  std::string choices;
  for (const std::string& c : plant_choices()) choices += (choices.empty() ? "" : ", ") + c;
  command.add_option("--plant", args.plants, "Plants to simulate, comma-separated: " + choices)
      ->delimiter(',')
      ->type_name("PLANT,...")
      ->capture_default_str();
}

void add_plot_formats_option(CLI::App& command, CommonArgs& args) {
  command
      .add_option("--plots", args.plots,
                  "Draw every figure in these formats: png (the screen), pdf and svg (print, "
                  "vector); as plots.png, plots.pdf, plots.svg")
      ->type_name("png,pdf,svg");
}

void check_out(const CLI::App& command, const CommonArgs& args) {
  if (command.count("--out") > 0 && args.out.empty()) {
    throw InputError("--out: the output folder is empty");
  }
  if (command.get_option_no_throw("--plots") != nullptr && command.count("--plots") > 0 &&
      args.plots.empty()) {
    throw InputError("--plots: give at least one format: png, pdf or svg, comma-separated");
  }
}

}  // namespace wmr
