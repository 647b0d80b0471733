#include "output/run_files.hpp"

#include <nlohmann/json.hpp>

#include "core/format.hpp"
#include "git_commit.hpp"
#include "output/log_csv.hpp"
#include "output/output_dir.hpp"
#include "output/param_json.hpp"
#include "output/resolved_scenario.hpp"
#include "sim/simulation.hpp"
#include "version.hpp"

namespace wmr {

namespace {

nlohmann::json number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json metrics_json(const std::vector<MetricField>& fields) {
  nlohmann::json out = nlohmann::json::object();
  for (const MetricField& f : fields) out[f.name] = number(f.value);
  return out;
}

nlohmann::json plant_json(const PlantRun& p) {
  nlohmann::json out = nlohmann::json::object();
  if (!p.engine.empty()) out["engine"] = p.engine;
  out["rows"] = p.log.rows.size();
  if (p.log.failure) out["failure"] = *p.log.failure;
  out.update(metrics_json(p.metrics.fields()));
  if (!p.channels.empty()) {
    nlohmann::json channels = nlohmann::json::object();
    for (const ChannelSummary& c : p.channels) {
      channels[c.name] = {
          {"max_abs", number(c.max_abs)}, {"mean", number(c.mean)}, {"final", number(c.final)}};
    }
    out["channels"] = std::move(channels);
  }
  return out;
}

}  // namespace

std::string summary_json(const Scenario& scenario, const ScenarioRun& run) {
  nlohmann::json json;
  json["wmr_version"] = kWmrVersion;
  json["git_commit"] = kGitCommit;
  json["scenario"] = scenario.name;
  json["source"] = scenario.source.string();
  json["status"] = run.failed() ? "failed" : "ok";
  json["steps"] = step_count(scenario.timing);
  nlohmann::json overrides = nlohmann::json::array();
  for (const Override& o : scenario.overrides) {
    overrides.push_back({{"origin", o.origin}, {"key", o.key}, {"value", o.value}});
  }
  json["overrides"] = std::move(overrides);
  json["controller"] = {{"type", scenario.controller.type},
                        {"gains", describe_gains(scenario.controller)}};
  json["robot"] = {{"model", scenario.model->source.string()},
                   {"wheel_radius", number(scenario.robot.wheel_radius)},
                   {"track_width", number(scenario.robot.track_width)},
                   {"controller_wheel_radius", number(scenario.controller_geometry.wheel_radius)},
                   {"controller_track_width", number(scenario.controller_geometry.track_width)}};
  nlohmann::json parameters = nlohmann::json::object();
  JsonParams writer(parameters);
  Scenario::fields(scenario, writer);
  json["parameters"] = std::move(parameters);
  nlohmann::json plants = nlohmann::json::object();
  for (const PlantRun& p : run.plants) plants[p.log.plant] = plant_json(p);
  json["plants"] = std::move(plants);
  if (run.gap) {
    nlohmann::json comparison = metrics_json(run.gap->fields());
    comparison["between"] = run.plants[0].log.plant + " and " + run.plants[1].log.plant;
    json["comparison"] = std::move(comparison);
  }
  // UTF-8 whatever the paths hold: a byte of another encoding becomes U+FFFD.
  return json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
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
  write_file(dir / kResolvedScenarioName, resolved_scenario_yaml(scenario));
  write_file(dir / "summary.json", summary_json(scenario, run));
}

}  // namespace wmr
