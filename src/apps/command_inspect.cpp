#include "apps/command_inspect.hpp"

#include <cctype>
#include <filesystem>
#include <ostream>

#include "apps/cli.hpp"
#include "core/error.hpp"
#include "output/resolved_scenario.hpp"
#include "output/robot_report.hpp"
#include "scenario/load.hpp"

namespace wmr {

namespace {

// A URDF's robot gets this scenario around it; the model arrives as an override (quoted), never
// as part of this text, whatever its file name holds.
constexpr const char* kAroundARobot =
    "name: inspect\nduration: 40\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n";

bool is_urdf(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".urdf" || extension == ".xml";
}

}  // namespace

int command_inspect(const CommonArgs& args, std::ostream& out, const StopToken& stop) {
  const Scenario scenario = [&] {
    std::vector<Override> overrides = overrides_of(args);
    if (!is_urdf(args.scenario)) return load_scenario(args.scenario, overrides, stop);
    // An override's value is read as YAML (so that `--set initial_pose=[0,0,0]` works): the
    // file name goes in quoted, so that `my bot #2.urdf` stays one name.
    overrides.insert(overrides.begin(),
                     Override{"robot.model", yaml_quoted(args.scenario), "inspect"});
    std::error_code ec;
    const std::filesystem::path here = std::filesystem::current_path(ec);
    return parse_scenario(kAroundARobot, args.scenario, ec ? std::filesystem::path(".") : here,
                          overrides, stop);
  }();
  out << robot_report_text(scenario);
  return kExitOk;
}

}  // namespace wmr
