#include "experiment/run.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "core/format.hpp"
#include "core/text.hpp"
#include "io/json_writer.hpp"
#include "io/log_csv.hpp"
#include "io/output_dir.hpp"
#include "plant/bullet_plant.hpp"
#include "plant/kinematic_plant.hpp"
#include "plant/runaway.hpp"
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

std::vector<std::string> plant_names() { return {"kinematic", "bullet", "both"}; }

std::vector<PlantKind> parse_plant_kinds(const std::vector<std::string>& names) {
  bool kinematic = false;
  bool bullet = false;
  for (const std::string& name : names) {
    if (name == "kinematic" || name == "both") kinematic = true;
    if (name == "bullet" || name == "both") bullet = true;
    if (name != "kinematic" && name != "bullet" && name != "both") {
      throw InputError("--plant: unknown plant \"" + shown(name) +
                       "\"; expected kinematic, bullet or both");
    }
  }
  std::vector<PlantKind> kinds;
  if (kinematic) kinds.push_back(PlantKind::kKinematic);
  if (bullet) kinds.push_back(PlantKind::kBullet);
  return kinds;
}

std::unique_ptr<Plant> make_plant(PlantKind kind, const Scenario& scenario) {
  switch (kind) {
    case PlantKind::kKinematic:
      // The ideal robot has the model's true geometry; the controller may believe otherwise.
      return std::make_unique<KinematicPlant>(scenario.robot, scenario.model.get(),
                                              runaway_limits(*scenario.model, scenario.physics));
    case PlantKind::kBullet:
      return std::make_unique<BulletPlant>(*scenario.model, scenario.physics,
                                           scenario.controller_geometry);
  }
  throw std::logic_error("unhandled plant kind");
}

std::vector<MetricField> PlantGap::fields() const {
  RmsAndMax gap, heading_gap, gap_settled;
  for (std::size_t i = 0; i < t.size(); ++i) {
    gap.add(position[i]);
    heading_gap.add(heading[i]);
    if (t[i] >= transient) gap_settled.add(position[i]);
  }
  return {{"rms_position_gap", "m", gap.rms()},
          {"max_position_gap", "m", gap.max()},
          {"rms_heading_gap", "rad", heading_gap.rms()},
          {"max_heading_gap", "rad", heading_gap.max()},
          {"rms_position_gap_settled", "m", gap_settled.rms()},
          {"max_position_gap_settled", "m", gap_settled.max()}};
}

const ChannelSummary* PlantRun::channel(std::string_view name) const {
  for (const ChannelSummary& c : channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const char* plant_name(PlantKind kind) {
  return kind == PlantKind::kKinematic ? "kinematic" : "bullet";
}

PlantGap compare_runs(const PlantRun& a, const PlantRun& b, double transient) {
  PlantGap gap;
  gap.transient = transient;
  const std::size_t rows = std::min(a.log.rows.size(), b.log.rows.size());
  for (std::size_t i = 0; i < rows; ++i) {
    const Pose2& pa = a.log.rows[i].pose;
    const Pose2& pb = b.log.rows[i].pose;
    gap.t.push_back(a.log.rows[i].t);
    gap.position.push_back(std::hypot(pb.x - pa.x, pb.y - pa.y));
    gap.heading.push_back(wrap_angle(pb.theta - pa.theta));
  }
  return gap;
}

PlantRun run_plant(const Scenario& scenario, Plant& plant, bool record_snapshots) {
  const auto trajectory = make_trajectory(scenario.trajectory);
  const auto controller =
      make_controller(scenario.controller, scenario.controller_geometry, *trajectory);
  PlantRun run;
  run.log = simulate(*trajectory, *controller, plant, scenario.initial_pose, scenario.timing,
                     record_snapshots);
  const Polyline path = Polyline::sample(*trajectory, scenario.timing.duration,
                                         scenario.timing.dt / kPathSamplesPerStep);
  run.cross_track = cross_track_distances(run.log, path);
  run.metrics =
      compute_metrics(run.log, run.cross_track, scenario.timing.duration, scenario.metrics);
  run.channels = summarise_channels(run.log);
  return run;
}

bool ScenarioRun::failed() const {
  for (const PlantRun& p : plants) {
    if (p.log.failure) return true;
  }
  return false;
}

void check_run_budget(const Scenario& scenario, const std::vector<PlantKind>& plants) {
  if (std::find(plants.begin(), plants.end(), PlantKind::kBullet) == plants.end()) return;
  const double steps = physics_step_count(scenario.physics, scenario.timing.duration);
  if (!(steps <= static_cast<double>(kMaxPhysicsSteps))) {
    throw InputError(shown(scenario.source.string(), 200) + ": physics.dt: the " +
                     plant_name(PlantKind::kBullet) + " run needs " + describe_count(steps) +
                     " physics steps (physics.settle_time and duration over physics.dt); the "
                     "limit is " +
                     std::to_string(kMaxPhysicsSteps));
  }
}

ScenarioRun run_scenario(const Scenario& scenario, const std::vector<PlantKind>& plants,
                         bool record_snapshots) {
  check_run_budget(scenario, plants);
  ScenarioRun run;
  for (const PlantKind kind : plants) {
    const auto plant = make_plant(kind, scenario);
    run.plants.push_back(run_plant(scenario, *plant, record_snapshots));
  }
  if (run.plants.size() == 2) {
    run.gap = compare_runs(run.plants[0], run.plants[1], run.plants[0].metrics.transient);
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
      .text("model", scenario.model->source.string())
      .number("wheel_radius", scenario.robot.wheel_radius)
      .number("track_width", scenario.robot.track_width)
      .number("controller_wheel_radius", scenario.controller_geometry.wheel_radius)
      .number("controller_track_width", scenario.controller_geometry.track_width)
      .end_object();
  const ControllerSpec& spec = scenario.controller;
  const CarrotIolParams& c = spec.carrot_iol;
  json.begin_object("controller").text("type", controller_type_name(spec.type));
  switch (spec.type) {
    case ControllerType::kCarrotIol:
      json.number("k_l", c.k_l)
          .number("k_theta", c.k_theta)
          .text("derivative_form", c.derivative_form == DerivativeForm::kExact ? "exact" : "paper");
      break;
    case ControllerType::kCarrotClassic:
      json.number("k_heading", spec.carrot_classic.k_heading)
          .text("speed",
                spec.carrot_classic.speed == CarrotSpeed::kReference ? "reference" : "distance")
          .number("k_distance", spec.carrot_classic.k_distance);
      break;
    case ControllerType::kPurePursuit:
      json.number("lookahead", spec.pure_pursuit.lookahead)
          .number("k_speed", spec.pure_pursuit.k_speed);
      break;
    case ControllerType::kPointOffsetIol:
      json.number("b_offset", spec.point_offset_iol.b_offset)
          .number("k_x", spec.point_offset_iol.k_x)
          .number("k_y", spec.point_offset_iol.k_y);
      break;
    case ControllerType::kKanayama:
      json.number("k_x", spec.kanayama.k_x)
          .number("k_y", spec.kanayama.k_y)
          .number("k_theta", spec.kanayama.k_theta);
      break;
  }
  json.number("rho", c.rho);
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
    if (!p.channels.empty()) {
      json.begin_object("channels");
      for (const ChannelSummary& channel : p.channels) {
        json.begin_object(channel.name)
            .number("max_abs", channel.max_abs)
            .number("mean", channel.mean)
            .number("final", channel.final)
            .end_object();
      }
      json.end_object();
    }
    json.end_object();
  }
  json.end_object();
  if (run.gap) {
    json.begin_object("comparison");
    json.text("between", run.plants[0].log.plant + " and " + run.plants[1].log.plant);
    for (const MetricField& f : run.gap->fields()) json.number(f.name, f.value);
    json.end_object();
  }
  json.end_object();
  return json.str();
}

void write_run_files(const std::filesystem::path& dir, const Scenario& scenario,
                     const ScenarioRun& run) {
  for (const PlantRun& p : run.plants) {
    write_file(dir / (p.log.plant + ".csv"), log_to_csv(p.log, p.cross_track));
  }
  if (run.gap) {
    std::string csv = "t,position_gap,heading_gap\n";
    for (std::size_t i = 0; i < run.gap->t.size(); ++i) {
      append_number(csv, run.gap->t[i]);
      csv += ',';
      append_number(csv, run.gap->position[i]);
      csv += ',';
      append_number(csv, run.gap->heading[i]);
      csv += '\n';
    }
    write_file(dir / "comparison.csv", csv);
  }
  write_file(dir / "summary.json", summary_json(scenario, run));
}

}  // namespace wmr
