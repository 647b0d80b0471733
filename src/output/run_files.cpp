#include "output/run_files.hpp"

#include <nlohmann/json.hpp>

#include "core/format.hpp"
#include "git_commit.hpp"
#include "output/log_csv.hpp"
#include "output/output_dir.hpp"
#include "output/param_json.hpp"
#include "output/resolved_scenario.hpp"
#include "output/robot_report.hpp"
#include "sim/engine_agreement.hpp"
#include "sim/simulation.hpp"
#include "version.hpp"

namespace wmr {

namespace {

nlohmann::json metrics_json(const std::vector<MetricField>& fields) {
  nlohmann::json out = nlohmann::json::object();
  for (const MetricField& f : fields) out[f.name] = json_number(f.value);
  return out;
}

nlohmann::json plant_json(const PlantRun& p) {
  nlohmann::json out = nlohmann::json::object();
  if (!p.engine.empty()) out["engine"] = p.engine;
  out["rows"] = p.log.rows.size();
  if (p.log.failure) out["failure"] = *p.log.failure;
  out.update(metrics_json(p.metrics.fields()));
  out["warnings"] = p.warnings;
  if (p.refinement) {
    const StepRefinementRecord& r = *p.refinement;
    nlohmann::json checks = nlohmann::json::array();
    for (const StepHalfCheck& c : r.checks) {
      checks.push_back({{"step", json_number(c.step)},
                        {"rms_position_gap", json_number(c.rms_position_gap)},
                        {"max_position_gap", json_number(c.max_position_gap)}});
    }
    out["step_refinement"] = {
        {"step_key", r.step_key},      {"default_step", json_number(r.default_step)},
        {"step", json_number(r.step)}, {"tolerance", json_number(r.tolerance)},
        {"converged", r.converged},    {"checks", std::move(checks)}};
    if (!r.stopped.empty()) out["step_refinement"]["stopped"] = r.stopped;
  }
  if (!p.channels.empty()) {
    nlohmann::json channels = nlohmann::json::object();
    for (const ChannelSummary& c : p.channels) {
      channels[c.name] = {{"max_abs", json_number(c.max_abs)},
                          {"mean", json_number(c.mean)},
                          {"final", json_number(c.final)}};
    }
    out["channels"] = std::move(channels);
  }
  return out;
}

std::string gap_csv(const PlantGap& gap) {
  std::string csv = "t,position_gap,heading_gap\n";
  for (std::size_t i = 0; i < gap.t.size(); ++i) {
    append_number(csv, gap.t[i]);
    csv += ',';
    append_number(csv, gap.position[i]);
    csv += ',';
    append_number(csv, gap.heading[i]);
    csv += '\n';
  }
  return csv;
}

nlohmann::json comparisons_json(const ScenarioRun& run) {
  nlohmann::json out = nlohmann::json::array();
  for (const PlantPair& pair : run.pairs) {
    nlohmann::json entry = metrics_json(pair.gap.fields());
    entry["a"] = run.plants[pair.a].log.plant;
    entry["b"] = run.plants[pair.b].log.plant;
    entry["file"] = comparison_file(run, pair);
    out.push_back(std::move(entry));
  }
  return out;
}

nlohmann::json agreement_json(const EngineAgreement& agreement) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const MetricAgreement& m : agreement.metrics) {
    nlohmann::json values = nlohmann::json::object();
    for (const auto& [plant, value] : m.engines) values[plant] = json_number(value);
    metrics[m.name] = {{"unit", m.unit},
                       {"values", std::move(values)},
                       {"difference", json_number(m.difference)},
                       {"tolerance", json_number(m.tolerance)},
                       {"engines_gap", json_number(m.engines_gap)},
                       {"verdict", m.verdict}};
  }
  const AgreementTolerance& t = kEngineAgreementTolerance;
  return {{"reference", agreement.reference},
          {"engines", agreement.engines},
          {"tolerance_rule", {{"relative", t.relative}, {"length", t.length}, {"angle", t.angle}}},
          {"metrics", std::move(metrics)}};
}

}  // namespace

std::string comparison_file(const ScenarioRun& run, const PlantPair& pair) {
  if (run.pairs.size() == 1) return "comparison.csv";
  return "comparison_" + run.pair_name(pair, '_') + ".csv";
}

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
  // What wmr made of the robot (as `wmr inspect` prints it), and what the controller believes.
  json["robot"] = robot_report_json(scenario);
  json["robot"]["controller_wheel_radius"] = json_number(scenario.controller_geometry.wheel_radius);
  json["robot"]["controller_track_width"] = json_number(scenario.controller_geometry.track_width);
  nlohmann::json parameters = nlohmann::json::object();
  JsonParams writer(parameters);
  Scenario::fields(scenario, writer);
  json["parameters"] = std::move(parameters);
  nlohmann::json plants = nlohmann::json::object();
  for (const PlantRun& p : run.plants) plants[p.log.plant] = plant_json(p);
  json["plants"] = std::move(plants);
  // The scenario's warnings ("scenario: <warning>"), then every plant's ("<plant>: <warning>");
  // empty for a run within bounds.
  nlohmann::json warnings = nlohmann::json::array();
  for (const std::string& w : run.warnings) warnings.push_back("scenario: " + w);
  for (const PlantRun& p : run.plants) {
    for (const std::string& w : p.warnings) warnings.push_back(p.log.plant + ": " + w);
  }
  json["warnings"] = std::move(warnings);
  if (!run.pairs.empty()) {
    nlohmann::json comparison = metrics_json(run.pairs.front().gap.fields());
    comparison["between"] = run.plants[0].log.plant + " and " + run.plants[1].log.plant;
    json["comparison"] = std::move(comparison);
    json["comparisons"] = comparisons_json(run);
  }
  if (const auto agreement = engine_agreement(run))
    json["engine_agreement"] = agreement_json(*agreement);
  if (!run.step_checks.empty()) {
    nlohmann::json checks = nlohmann::json::array();
    for (const StepCheck& c : run.step_checks) {
      checks.push_back({{"plant", c.plant},
                        {"step_key", c.step_key},
                        {"step", json_number(c.step)},
                        {"half_step", json_number(0.5 * c.step)},
                        {"rms_position_gap", json_number(c.rms_position_gap)},
                        {"max_position_gap", json_number(c.max_position_gap)},
                        {"tolerance", json_number(c.tolerance)}});
    }
    json["step_checks"] = std::move(checks);
  }
  // UTF-8 whatever the paths hold: a byte of another encoding becomes U+FFFD.
  return json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void write_run_files(const std::filesystem::path& dir, const Scenario& scenario,
                     const ScenarioRun& run, const StopToken& stop) {
  for (const PlantRun& p : run.plants) {
    FileWriter csv(dir / (p.log.plant + ".csv"), stop);
    log_csv_blocks(
        p.log, p.cross_track, [&](std::string_view block) { csv.write(block); }, stop);
    csv.close();
  }
  for (const PlantPair& pair : run.pairs) {
    write_file(dir / comparison_file(run, pair), gap_csv(pair.gap), stop);
  }
  // With more than two plants comparison.csv is kept as the first pair's, for old readers.
  if (run.pairs.size() > 1) {
    write_file(dir / "comparison.csv", gap_csv(run.pairs.front().gap), stop);
  }
  write_file(dir / kResolvedScenarioName, resolved_scenario_yaml(scenario));
  write_file(dir / "summary.json", summary_json(scenario, run));
}

}  // namespace wmr
