#include "apps/command_compare.hpp"

#include <algorithm>
#include <iomanip>
#include <ostream>

#include "apps/cli.hpp"
#include "apps/console.hpp"
#include "core/format.hpp"
#include "core/text.hpp"
#include "experiment/compare.hpp"
#include "experiment/run.hpp"
#include "experiment/run_outputs.hpp"
#include "output/output_dir.hpp"
#include "output/resolved_scenario.hpp"
#include "plot/plots.hpp"

namespace fs = std::filesystem;

namespace wmr {

int command_compare(const CommonArgs& args, const std::vector<std::string>& controller_names,
                    std::ostream& out, std::ostream& err, const StopToken& stop) {
  const std::vector<std::string> types = parse_controller_list(controller_names);
  const Scenario base = load_scenario(args.scenario, overrides_of(args));
  const std::vector<std::string> plants = plants_of(args);
  check_run_budget(base, plants);
  check_plants_build(base, plants);
  const fs::path dir =
      args.out.empty() ? fs::path("renders") / (base.name + "_compare") : fs::path(args.out);
  StagedDirectory staged(dir, "compare", stop);
  staged.check_room("point_offset_iol/comparison.csv");
  // The scenario every controller ran, before its `controller.type`: `wmr compare` on it with
  // the same --controllers compares them again.
  write_file(staged.path() / kResolvedScenarioName, resolved_scenario_yaml(base));
  const Progress progress = work_progress(err, args.quiet);
  progress.start(types.size() * progress_units(base, plants), "compare");
  const std::vector<ControllerRun> runs = run_comparison(base, types, plants, stop, progress);
  progress.finish();
  const std::vector<CompareRow> rows = write_comparison_files(staged.path(), runs, stop);
  if (!args.no_plots) {
    // Each controller's runs are in the folder of its name.
    const std::string problem =
        write_compare_plots(staged.path(), base.name, types, plants, stop, plot_formats_of(base));
    if (!problem.empty()) err << "wmr: " << problem << '\n';
  }
  stop.throw_if_stopped();
  staged.commit();
  if (!args.quiet) {
    for (const ControllerRun& entry : runs) print_warnings(err, entry.run, entry.type + ", ");
  }
  if (!args.quiet) {
    out << base.name << ": " << types.size() << " controllers\n";
    out << std::left << std::setw(18) << "controller" << std::setw(11) << "plant" << std::setw(22)
        << "rms cross-track [mm]" << std::setw(30) << "max cross-track, settled [mm]"
        << "peak wheel [rad/s]\n";
    for (const CompareRow& r : rows) {
      out << std::setw(18) << r.controller << std::setw(11) << r.plant << std::setw(22)
          << format_fixed(1e3 * r.rms_cross_track, 1) << std::setw(30)
          << format_fixed(1e3 * r.max_cross_track_settled, 1) << format_fixed(r.peak_wheel_speed, 2)
          << (r.failed ? "  FAILED" : "") << '\n';
    }
    out << "outputs: " << shown(dir.string(), 200) << "/compare.md\n";
  }
  const auto failed =
      std::count_if(rows.begin(), rows.end(), [](const CompareRow& r) { return r.failed; });
  if (failed) {
    err << "wmr: " << failed
        << " of the compared runs stopped early on a fault (see compare.csv)\n";
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace wmr
