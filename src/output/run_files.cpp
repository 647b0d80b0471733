#include "output/run_files.hpp"

#include "core/format.hpp"
#include "output/json_writer.hpp"
#include "output/log_csv.hpp"
#include "output/output_dir.hpp"
#include "sim/simulation.hpp"
#include "version.hpp"

namespace wmr {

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
                     const ScenarioRun& run, const StopToken& stop) {
  for (const PlantRun& p : run.plants) {
    write_file(dir / (p.log.plant + ".csv"), log_to_csv(p.log, p.cross_track, stop));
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
