#include "apps/command_args.hpp"

#include <CLI/CLI.hpp>

#include "core/error.hpp"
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
  return overrides;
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

void check_out(const CLI::App& command, const CommonArgs& args) {
  if (command.count("--out") > 0 && args.out.empty()) {
    throw InputError("--out: the output folder is empty");
  }
}

}  // namespace wmr
