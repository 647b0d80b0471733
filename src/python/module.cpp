// The native half of the Python package `wmr` (src/python/wmr/ is the other): loading and
// validating scenarios, running them on the plants with the GIL released, and the results as
// numpy arrays. The Python half shapes them into wmr.Result and friends.

#include <dlfcn.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "control/controller_spec.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"
#include "core/stop.hpp"
#include "core/text.hpp"
#include "experiment/compare.hpp"
#include "experiment/run.hpp"
#include "experiment/run_outputs.hpp"
#include "experiment/sweep.hpp"
#include "output/log_csv.hpp"
#include "output/param_json.hpp"
#include "output/resolved_scenario.hpp"
#include "output/run_files.hpp"
#include "python/interrupts.hpp"
#include "python/native_run.hpp"
#include "python/path_bindings.hpp"
#include "python/python_controller.hpp"
#include "python/sweep_bindings.hpp"
#include "scenario/load.hpp"
#include "version.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace wmr {

namespace {

py::dict compare_row_dict(const CompareRow& row) {
  py::dict out;
  out["controller"] = row.controller;
  out["plant"] = row.plant;
  out["gains"] = row.gains;
  out["failed"] = row.failed;
  out["rms_cross_track"] = row.rms_cross_track;
  out["max_cross_track"] = row.max_cross_track;
  out["rms_cross_track_settled"] = row.rms_cross_track_settled;
  out["rms_distance_settled"] = row.rms_distance_settled;
  out["peak_wheel_speed"] = row.peak_wheel_speed;
  out["limited_fraction"] = row.limited_fraction;
  out["max_slip"] = row.max_slip;
  return out;
}

// The run, and with `out` its output folder as `wmr run --out` writes it (RunOutputs: staged
// before the run, so that a folder that may not be replaced is refused before any work).
// What kept the plots from being drawn goes to `plot_problem`.
ScenarioRun run_into(const Scenario& scenario, const std::vector<std::string>& plants,
                     const std::optional<std::string>& out, bool plots, const StopToken& stop,
                     const ControllerFactory& make, std::string& plot_problem) {
  std::optional<RunOutputs> outputs;
  if (out) {
    require_output_tools(scenario);
    outputs.emplace(fs::path(*out), stop);
  }
  ScenarioRun result =
      run_scenario(scenario, plants, out && scenario.render.enabled, stop, {}, make);
  if (outputs) {
    plot_problem = outputs->write(scenario, result, plants, plots);
    outputs->commit();
  }
  return result;
}

py::dict run(const LoadedScenario& loaded, const std::vector<std::string>& plant_words,
             const py::object& controller, std::optional<std::uint64_t> interrupts_since,
             const std::optional<std::string>& out, bool plots, bool give_path, bool give_plant) {
  const Scenario& scenario = *loaded.scenario;
  const std::vector<std::string> plants = parse_plant_names(plant_words);
  check_run_budget(scenario, plants);
  const ActiveCall active;
  InterruptWatch watch(interrupts_since);
  std::string plot_problem;
  if (controller.is_none()) {
    const ScenarioRun result = watched<ScenarioRun>(watch, [&](const StopToken& stop) {
      check_plants_build(scenario, plants, stop);
      return run_into(scenario, plants, out, plots, stop, {}, plot_problem);
    });
    warn_if(plot_problem);
    return run_dict(scenario, result);
  }
  const PythonControllerRuns own(controller, scenario, watch, give_path, give_plant);
  const ControllerFactory make = own.factory();
  // The run stays on this thread: the controller takes the GIL back at each step and checks
  // for Ctrl-C there; the plant steps without it.
  const ScenarioRun result = without_gil([&] {
    check_plants_build(scenario, plants);
    return run_into(scenario, plants, out, plots, {}, make, plot_problem);
  });
  warn_if(plot_problem);
  return run_dict(scenario, result);
}

py::dict compare(const LoadedScenario& loaded, const std::vector<std::string>& controller_words,
                 const std::vector<std::string>& plant_words,
                 std::optional<std::uint64_t> interrupts_since) {
  const Scenario& base = *loaded.scenario;
  const std::vector<std::string> types = parse_controller_list(controller_words);
  const std::vector<std::string> plants = parse_plant_names(plant_words);
  check_run_budget(base, plants);
  const ActiveCall active;
  InterruptWatch watch(interrupts_since);
  const std::vector<ControllerRun> runs =
      watched<std::vector<ControllerRun>>(watch, [&](const StopToken& stop) {
        check_plants_build(base, plants, stop);
        return run_comparison(base, types, plants, stop);
      });
  const std::vector<CompareRow> rows = compare_rows(runs);
  py::list run_list;
  for (const ControllerRun& r : runs)
    run_list.append(py::make_tuple(r.type, run_dict(r.scenario, r.run)));
  py::list row_list;
  for (const CompareRow& row : rows) row_list.append(compare_row_dict(row));
  py::dict out;
  out["runs"] = run_list;
  out["rows"] = row_list;
  out["csv"] = compare_csv(rows);
  out["markdown"] = compare_markdown(rows);
  return out;
}

// The sweep's points, validated as `wmr sweep` validates them (every value before any run).
py::list sweep_points(const LoadedScenario& loaded, const std::string& param,
                      const std::vector<std::string>& values,
                      const std::vector<std::string>& plant_words) {
  SweepOptions options;
  options.axes = {{param, values}};
  options.plants = parse_plant_names(plant_words);
  const ScenarioSource source = loaded.source;
  // Validating many values takes a while (about a millisecond each): off this thread, so that
  // Ctrl-C stops it.
  const ActiveCall active;
  InterruptWatch watch;
  std::vector<SweepPoint> points =
      watched<std::vector<SweepPoint>>(watch, [&](const StopToken& stop) {
        return prepare_sweep(
            [&](const std::vector<Override>& overrides) { return load_from(source, overrides); },
            loaded.scenario->overrides, options, stop);
      });
  py::list out;
  for (SweepPoint& point : points) {
    LoadedScenario scenario{std::make_shared<const Scenario>(std::move(point.scenario)), source};
    out.append(py::make_tuple(point.values.front(), point.folder, std::move(scenario)));
  }
  return out;
}

std::vector<std::string> builtin_plant_names() {
  std::vector<std::string> names;
  for (const PlantEntry& kind : builtin_plants().kinds()) names.push_back(kind.name);
  return names;
}

// The module's own file, for finding wmr's plugins and data from it.
fs::path module_file() {
  static const int kAnchor = 0;
  Dl_info info{};
  if (::dladdr(&kAnchor, &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  const fs::path file = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : file;
}

// The module sits below its root, in <root>/python/wmr/ in a build tree and
// <root>/lib/python3.X/dist-packages/wmr/ when installed: the first folder above it that
// holds share/wmr is the root (core/paths.hpp).
void find_install_root() {
  for (fs::path dir = module_file().parent_path(); !dir.empty() && dir != dir.root_path();
       dir = dir.parent_path()) {
    std::error_code ec;
    if (fs::is_directory(dir / "share" / "wmr", ec)) {
      set_install_root(dir);
      return;
    }
  }
}

void translate_errors() {
  // pybind11 hands the translator its exception by value.
  // NOLINTNEXTLINE(performance-unnecessary-value-param)
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const InputError& e) {
      const py::object scenario_error = py::module_::import("wmr.errors").attr("ScenarioError");
      PyErr_SetObject(scenario_error.ptr(), py::str(one_line(e.what())).ptr());
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const ExternalFailure& e) {
      // A write the system refused (a full disk) or a program that failed: Python's OSError.
      PyErr_SetString(PyExc_OSError, one_line(e.what()).c_str());
    }
  });
}

void bind_types(py::module_& m) {
  py::class_<Twist>(m, "Twist", "A body twist a controller may return instead of wheel speeds")
      .def(py::init([](double v, double w) {
             return Twist{v, w};
           }),
           py::arg("v"), py::arg("w"))
      .def_readonly("v", &Twist::linear, "[m/s]")
      .def_readonly("w", &Twist::angular, "[rad/s]")
      .def("__repr__", [](const Twist& t) {
        return "Twist(v=" + std::string(py::repr(py::float_(t.linear))) +
               ", w=" + std::string(py::repr(py::float_(t.angular))) + ")";
      });
  py::class_<LoadedScenario>(m, "NativeScenario")
      .def_property_readonly("name", [](const LoadedScenario& s) { return s.scenario->name; })
      .def_property_readonly("source",
                             [](const LoadedScenario& s) { return s.scenario->source.string(); })
      .def_property_readonly("duration",
                             [](const LoadedScenario& s) { return s.scenario->timing.duration; })
      .def_property_readonly("dt", [](const LoadedScenario& s) { return s.scenario->timing.dt; })
      .def_property_readonly("controller_type",
                             [](const LoadedScenario& s) { return s.scenario->controller.type; })
      .def_property_readonly(
          "controller",
          [](const LoadedScenario& s) { return describe_controller(s.scenario->controller); })
      .def_property_readonly("overrides",
                             [](const LoadedScenario& s) {
                               OverrideTriples out;
                               for (const Override& o : s.scenario->overrides)
                                 out.emplace_back(o.key, o.value, o.origin);
                               return out;
                             })
      .def("parameters_json",
           [](const LoadedScenario& s) {
             nlohmann::json parameters = nlohmann::json::object();
             JsonParams writer(parameters);
             Scenario::fields(*s.scenario, writer);
             return parameters.dump();
           })
      .def("robot",
           [](const LoadedScenario& s) {
             py::dict robot;
             robot["wheel_radius"] = s.scenario->robot.wheel_radius;
             robot["track_width"] = s.scenario->robot.track_width;
             robot["controller_wheel_radius"] = s.scenario->controller_geometry.wheel_radius;
             robot["controller_track_width"] = s.scenario->controller_geometry.track_width;
             return robot;
           })
      .def("path", [](const LoadedScenario& s) { return make_path(*s.scenario); })
      .def("resolved_yaml",
           [](const LoadedScenario& s) { return resolved_scenario_yaml(*s.scenario); })
      .def("with_overrides", [](const LoadedScenario& s, const OverrideTriples& more) {
        std::vector<Override> overrides = s.scenario->overrides;
        for (Override& o : overrides_of(more)) overrides.push_back(std::move(o));
        return load_with(s.source, overrides);
      });
}

}  // namespace

}  // namespace wmr

PYBIND11_MODULE(_wmr, m) {
  m.doc() = "The native half of wmr; use the package wmr.";
  // numpy's C API is looked up once, into a function-local static of pybind11's (2.10), the
  // first time an array is made. Made first by two threads at once, one waits for the static
  // holding the GIL while the other, importing numpy, waits for the GIL: for ever. The import
  // of this module runs on one thread, so the lookup happens here.
  py::module_::import("numpy");
  static_cast<void>(py::array_t<double>(0));
  wmr::find_install_root();
  wmr::translate_errors();
  wmr::bind_types(m);
  wmr::bind_path_types(m);
  wmr::bind_sweep(m);
  m.attr("version") = wmr::kWmrVersion;
  m.def("load", [](const std::string& path, const wmr::OverrideTriples& overrides) {
    return wmr::load_with({path, {}, {}, {}}, wmr::overrides_of(overrides));
  });
  m.def("parse", [](const std::string& text, const std::string& display_name,
                    const std::string& base_dir, const wmr::OverrideTriples& overrides) {
    return wmr::load_with({{}, text, display_name, base_dir}, wmr::overrides_of(overrides));
  });
  m.def("plants", &wmr::builtin_plant_names, "The plants built in, in the order runs use them");
  m.def("controllers", [] {
    return std::vector<std::string>(wmr::kControllerNames.begin(), wmr::kControllerNames.end());
  });
  m.def("run", &wmr::run, py::arg("scenario"), py::arg("plants"), py::arg("controller"),
        py::arg("interrupts_since") = py::none(), py::arg("out") = py::none(),
        py::arg("plots") = true, py::arg("give_path") = false, py::arg("give_plant") = false);
  m.def("interrupt_mark", &wmr::interrupt_mark,
        "The count of Ctrl-Cs so far, for runs that count from a sweep's start");
  m.def("compare", &wmr::compare, py::arg("scenario"), py::arg("controllers"), py::arg("plants"),
        py::arg("interrupts_since") = py::none());
  m.def("stop_for_exit", &wmr::stop_for_exit, py::arg("limit_s"),
        "Stops the runs in progress and waits for them, at most limit_s: for atexit");
  m.def("sweep_points", &wmr::sweep_points);
}
