#include "experiment/run.hpp"

#include "core/error.hpp"
#include "io/json_writer.hpp"
#include "io/log_csv.hpp"
#include "io/output_dir.hpp"
#include "plant/kinematic_plant.hpp"
#include "sim/simulation.hpp"
#include "trajectory/polyline.hpp"
#include "version.hpp"

namespace wmr {

namespace {

// The reference path is sampled four times per controller period for the cross-track
// distance: at 0.25 m/s and dt = 0.05 s that is a vertex every 3 mm, so cutting a sharp
// corner costs under 2 mm.
constexpr int kPathSamplesPerStep = 4;

}  // namespace

std::vector<std::string> plant_names() { return {"kinematic"}; }

PlantKind parse_plant_kind(const std::string& name) {
  if (name == "kinematic") return PlantKind::kKinematic;
  throw InputError("--plant: unknown plant \"" + name + "\"; expected kinematic");
}

std::unique_ptr<Plant> make_plant(PlantKind kind, const Scenario& scenario) {
  switch (kind) {
    case PlantKind::kKinematic:
      return std::make_unique<KinematicPlant>(scenario.robot);
  }
  throw std::logic_error("unhandled plant kind");
}

PlantRun run_plant(const Scenario& scenario, Plant& plant) {
  const auto trajectory = make_trajectory(scenario.trajectory);
  const CarrotIolController controller(scenario.controller, scenario.robot);
  PlantRun run;
  run.log = simulate(*trajectory, controller, plant, scenario.initial_pose, scenario.timing);
  const Polyline path = Polyline::sample(*trajectory, scenario.timing.duration,
                                         scenario.timing.dt / kPathSamplesPerStep);
  run.cross_track = cross_track_distances(run.log, path);
  run.metrics =
      compute_metrics(run.log, run.cross_track, scenario.timing.duration, scenario.metrics);
  return run;
}

bool ScenarioRun::failed() const {
  for (const PlantRun& p : plants) {
    if (p.log.failure) return true;
  }
  return false;
}

ScenarioRun run_scenario(const Scenario& scenario, const std::vector<PlantKind>& plants) {
  ScenarioRun run;
  for (const PlantKind kind : plants) {
    const auto plant = make_plant(kind, scenario);
    run.plants.push_back(run_plant(scenario, *plant));
  }
  return run;
}

std::string summary_json(const Scenario& scenario, const ScenarioRun& run) {
  JsonWriter json;
  json.begin_object();
  json.text("wmr_version", kWmrVersion);
  json.text("scenario", scenario.name);
  json.text("source", scenario.source.string());
  json.text("status", run.failed() ? "failed" : "ok");
  json.number("duration", scenario.timing.duration);
  json.number("dt", scenario.timing.dt);
  json.integer("steps", static_cast<long long>(step_count(scenario.timing)));
  json.text("trajectory", trajectory_type_name(scenario.trajectory));
  json.begin_object("robot")
      .number("wheel_radius", scenario.robot.wheel_radius)
      .number("track_width", scenario.robot.track_width)
      .end_object();
  const CarrotIolParams& c = scenario.controller;
  json.begin_object("controller")
      .number("k_l", c.k_l)
      .number("k_theta", c.k_theta)
      .number("rho", c.rho)
      .text("derivative_form", c.derivative_form == DerivativeForm::kExact ? "exact" : "paper");
  if (c.max_wheel_speed) {
    json.number("max_wheel_speed", *c.max_wheel_speed);
  } else {
    json.null("max_wheel_speed");
  }
  json.end_object();
  json.begin_object("plants");
  for (const PlantRun& p : run.plants) {
    json.begin_object(p.log.plant);
    json.integer("rows", static_cast<long long>(p.log.rows.size()));
    if (p.log.failure) json.text("failure", *p.log.failure);
    for (const MetricField& f : p.metrics.fields()) json.number(f.name, f.value);
    json.end_object();
  }
  json.end_object();
  json.end_object();
  return json.str();
}

void write_run_files(const std::filesystem::path& dir, const Scenario& scenario,
                     const ScenarioRun& run) {
  for (const PlantRun& p : run.plants) {
    write_file(dir / (p.log.plant + ".csv"), log_to_csv(p.log, p.cross_track));
  }
  write_file(dir / "summary.json", summary_json(scenario, run));
}

}  // namespace wmr
