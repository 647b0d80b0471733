#include "apps/command_run.hpp"

#include <ostream>

#include "apps/cli.hpp"
#include "apps/console.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "experiment/run.hpp"
#include "experiment/run_outputs.hpp"
#include "experiment/scenario_checks.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

// What `wmr run` checks before any work: the physics steps the plants would take, and what the
// frames need. `wmr validate` checks the same, so that its ok means that the run would start.
void check_before_run(const Scenario& scenario, const std::vector<std::string>& plants) {
  check_run_budget(scenario, plants);
  check_plants_build(scenario, plants);
  require_output_tools(scenario);
}

}  // namespace

int command_run(const CommonArgs& args, std::ostream& out, std::ostream& err,
                const StopToken& stop) {
  const Scenario scenario = load_scenario(args.scenario, overrides_of(args), stop);
  const std::vector<std::string> plants = plants_of(args);
  check_before_run(scenario, plants);
  if (args.check_steps) check_step_budgets(scenario, plants);
  const fs::path dir = args.out.empty() ? fs::path("renders") / scenario.name : fs::path(args.out);
  RunOutputs outputs(dir, stop);
  const Progress progress = work_progress(err, args.quiet);
  progress.start(progress_units(scenario, plants), "run");
  ScenarioRun run = run_scenario(scenario, plants, scenario.render.enabled, stop, progress);
  progress.finish();
  if (args.check_steps) check_steps(scenario, run, stop);
  const std::string problem =
      outputs.write(scenario, run, plants, !args.no_plots, progress_reporter(err, args.quiet));
  if (!problem.empty()) err << "wmr: " << problem << '\n';
  outputs.commit();
  if (!args.quiet) print_summary(out, scenario, run, dir);
  // Quiet keeps stderr for failures; the warnings stay in summary.json.
  if (!args.quiet) print_warnings(err, run);
  if (run.failed()) {
    for (const PlantRun& p : run.plants) {
      if (p.log.failure) {
        err << "wmr: " << shown(scenario.source.string(), 200) << ": the " << p.log.plant
            << " run stopped early: " << *p.log.failure << "\n";
        break;
      }
    }
    return kExitFailure;
  }
  return kExitOk;
}

int command_validate(const CommonArgs& args, std::ostream& out, std::ostream& err,
                     const StopToken& stop) {
  const Scenario scenario = load_scenario(args.scenario, overrides_of(args), stop);
  check_before_run(scenario, plants_of(args));
  if (!args.quiet) {
    for (const std::string& w : scenario_warnings(scenario, stop))
      err << "wmr: warning: " << w << '\n';
    out << shown(args.scenario, 200) << ": ok (" << scenario.name << ", "
        << step_count(scenario.timing) << " steps, trajectory "
        << trajectory_type_name(scenario.trajectory) << ")\n";
  }
  return kExitOk;
}

}  // namespace wmr
