#include "apps/command_inspect.hpp"

#include <filesystem>
#include <ostream>

#include "core/error.hpp"
#include "output/robot_report.hpp"
#include "scenario/load.hpp"

namespace wmr {

namespace {

// A URDF's robot gets this scenario around it; the model arrives as an override, a value and
// never YAML text, whatever its file name holds.
constexpr const char* kAroundARobot =
    "name: inspect\nduration: 40\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n";

bool is_urdf(const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  return extension == ".urdf" || extension == ".URDF" || extension == ".xml";
}

}  // namespace

int command_inspect(const CommonArgs& args, std::ostream& out, const StopToken& stop) {
  const Scenario scenario = [&] {
    std::vector<Override> overrides = overrides_of(args);
    if (!is_urdf(args.scenario)) return load_scenario(args.scenario, overrides, stop);
    overrides.insert(overrides.begin(), Override{"robot.model", args.scenario, "inspect"});
    return parse_scenario(kAroundARobot, args.scenario, std::filesystem::current_path(), overrides,
                          stop);
  }();
  out << robot_report_text(scenario);
  return kExitOk;
}

}  // namespace wmr
