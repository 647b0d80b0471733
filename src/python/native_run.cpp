#include "python/native_run.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <utility>

#include "output/log_csv.hpp"
#include "output/run_files.hpp"
#include "python/path_bindings.hpp"

namespace py = pybind11;

namespace wmr {

namespace {

py::dict plant_dict(RunTables::Plant& plant) {
  py::dict columns;
  for (std::size_t j = 0; j < plant.names.size(); ++j) {
    columns[py::str(plant.names[j])] = array_of(plant.columns[j]);
  }
  py::dict out;
  out["name"] = plant.name;
  out["engine"] = plant.engine;
  out["failure"] = plant.failure ? py::object(py::str(*plant.failure)) : py::none();
  out["columns"] = columns;
  return out;
}

}  // namespace

Scenario load_from(const ScenarioSource& source, const std::vector<Override>& overrides) {
  if (!source.file.empty()) return load_scenario(source.file, overrides);
  return parse_scenario(source.text, source.display_name, source.base_dir, overrides);
}

LoadedScenario load_with(const ScenarioSource& source, const std::vector<Override>& overrides) {
  return {std::make_shared<const Scenario>(load_from(source, overrides)), source};
}

std::vector<Override> overrides_of(const OverrideTriples& triples) {
  std::vector<Override> overrides;
  overrides.reserve(triples.size());
  for (const auto& [key, value, origin] : triples) {
    std::string assignment = key;
    assignment += '=';
    assignment += value;
    Override parsed = parse_override(assignment);
    parsed.origin = origin;
    overrides.push_back(std::move(parsed));
  }
  return overrides;
}

RunTables run_tables(const Scenario& scenario, const ScenarioRun& run) {
  RunTables tables;
  for (const PlantRun& p : run.plants) {
    RunTables::Plant& plant = tables.plants.emplace_back();
    plant.name = p.log.plant;
    plant.engine = p.engine;
    plant.failure = p.log.failure;
    plant.names = common_log_columns();
    plant.names.insert(plant.names.end(), p.log.extra_names.begin(), p.log.extra_names.end());
    const std::size_t rows = p.log.rows.size();
    plant.columns.assign(plant.names.size(), std::vector<double>(rows));
    std::vector<double> values;
    for (std::size_t i = 0; i < rows; ++i) {
      log_row_values(p.log, p.cross_track, i, values);
      for (std::size_t j = 0; j < values.size(); ++j) plant.columns[j][i] = values[j];
    }
  }
  for (const PlantPair& pair : run.pairs) {
    tables.gaps.push_back({run.plants[pair.a].log.plant, run.plants[pair.b].log.plant, pair.gap.t,
                           pair.gap.position, pair.gap.heading});
  }
  tables.summary_json = summary_json(scenario, run);
  return tables;
}

py::dict run_dict(RunTables tables) {
  py::list plants;
  for (RunTables::Plant& p : tables.plants) plants.append(plant_dict(p));
  py::list gaps;
  for (const RunTables::Gap& pair : tables.gaps) {
    py::dict gap;
    gap["a"] = pair.a;
    gap["b"] = pair.b;
    gap["t"] = array_of(pair.t);
    gap["position"] = array_of(pair.position);
    gap["heading"] = array_of(pair.heading);
    gaps.append(gap);
  }
  py::dict out;
  out["plants"] = plants;
  out["gaps"] = gaps;
  out["summary_json"] = tables.summary_json;
  return out;
}

py::dict run_dict(const Scenario& scenario, const ScenarioRun& run) {
  return run_dict(run_tables(scenario, run));
}

void warn_if(const std::string& problem) {
  if (!problem.empty()) py::module_::import("warnings").attr("warn")("wmr: " + problem);
}

PythonControllerRuns::PythonControllerRuns(const py::object& controller, const Scenario& scenario,
                                           InterruptWatch& watch, bool give_path, bool give_plant)
    : target_(controller), watch_(watch), give_plant_(give_plant) {
  if (!is_python_controller(controller)) {
    throw py::type_error(
        "controller: give a function fn(t, pose, reference) or an object "
        "with step(t, pose, reference)");
  }
  // The controller may keep the path past the run: it owns its trajectory.
  path_ = give_path ? make_path(scenario) : py::none();
}

ControllerFactory PythonControllerRuns::factory() const {
  const PythonControllerInputs inputs{path_.is_none() ? py::handle() : py::handle(path_),
                                      give_plant_};
  return [target = target_, &watch = watch_, inputs](const Scenario&, const Trajectory&) {
    return std::make_unique<PythonController>(target, watch, inputs);
  };
}

OverrideTriples triples_of(const std::vector<Override>& overrides) {
  OverrideTriples out;
  for (const Override& o : overrides) out.emplace_back(o.key, o.value, o.origin);
  return out;
}

}  // namespace wmr
