#include "python/sweep_bindings.hpp"

#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <deque>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "experiment/parallel.hpp"
#include "experiment/sweep.hpp"
#include "experiment/sweep_outputs.hpp"
#include "output/output_dir.hpp"
#include "output/resolved_scenario.hpp"
#include "output/run_files.hpp"
#include "python/native_run.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace wmr {

namespace {

SweepOptions sweep_options(const std::string& param, const std::vector<std::string>& values,
                           const std::vector<std::string>& plant_words, unsigned jobs) {
  SweepOptions options;
  options.axes = {{param, values}};
  options.plants = parse_plant_names(plant_words);
  options.jobs = jobs;
  return options;
}

ScenarioLoader loader_of(const ScenarioSource& source) {
  return [source](const std::vector<Override>& overrides) { return load_from(source, overrides); };
}

constexpr std::size_t kShownFolderLength = 200;  // as the command line shows an output folder

// A sweep's output folder as `wmr sweep --out DIR` makes it: staged, with the scenario every
// run starts from, and room checked for every run's folder before any work.
class SweepFolder {
 public:
  SweepFolder(const fs::path& dir, const Scenario& base, const std::vector<SweepPoint>& points,
              const StopToken& stop)
      : staged_(dir, "sweep", stop), shown_dir_(shown(dir.string(), kShownFolderLength)) {
    for (const SweepPoint& p : points) staged_.check_room(p.folder + ".partial/comparison.csv");
    write_file(staged_.path() / kResolvedScenarioName, resolved_scenario_yaml(base));
  }

  const fs::path& path() const { return staged_.path(); }

  // sweep.csv, sweep.md and (with `plots`) the plots, then the commit. Returns what kept the
  // plots from being drawn, or "".
  std::string finish(const std::vector<SweepPoint>& points,
                     const std::vector<SweepRunSummary>& summaries, const SweepOptions& options,
                     bool plots, const StopToken& stop) {
    // Every run is whole by now: any attempt's folder still here belongs to one that died.
    remove_lost_attempts(staged_.path(), points);
    const SweepOutcome outcome = finish_sweep(points, summaries, options, staged_.path());
    std::string problem;
    if (plots && !points.empty()) {
      problem = draw_sweep_plots(staged_.path(), points, options, outcome, stop);
    }
    staged_.commit();
    return problem;
  }

  // After a Ctrl-C, once no run writes any more: sweep.csv and sweep.md of the runs that
  // finished (the rest marked interrupted), kept as the command line keeps them; what became
  // of them, in words, or why they could not be kept (a full disk: the staged folder then goes).
  std::string keep_interrupted(const std::vector<SweepPoint>& points,
                               const std::vector<SweepRunSummary>& summaries,
                               const SweepOptions& options) {
    try {
      remove_lost_attempts(staged_.path(), points);
      const SweepOutcome outcome = finish_sweep(points, summaries, options, staged_.path());
      remove_interrupted_runs(staged_.path(), outcome);
      return keep_interrupted_sweep(staged_, shown_dir_, points.size() - outcome.interrupted,
                                    points.size(), outcome.interrupted > 0);
    } catch (const std::exception& e) {
      return std::string("the finished runs could not be kept: ") + e.what();
    }
  }

 private:
  StagedDirectory staged_;
  std::string shown_dir_;  // the output folder as the user gave it
};

// With the GIL, while no exception is set (a KeyboardInterrupt is held meanwhile and raised
// after): keeps what an interrupted sweep finished in `folder`, and says so in a Python
// warning.
void keep_and_warn(SweepFolder& folder, const std::vector<SweepPoint>& points,
                   const std::vector<SweepRunSummary>& summaries, const SweepOptions& options) {
  const std::string text = "wmr: interrupted: " + without_gil([&] {
                             return folder.keep_interrupted(points, summaries, options);
                           });
  if (PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 1) != 0) {
    // Warnings made errors (-W error): the KeyboardInterrupt still follows, and the note is
    // written where the user sees it.
    PyErr_Clear();
    std::cerr << text << std::endl;
  }
}

// What a worker hands the thread that holds the GIL.
struct FinishedRun {
  std::size_t index = 0;
  RunTables run;
};

// The state the threads of a sweep share; the mutex guards every member below it.
struct SweepBoard {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<bool> validated;       // by point index
  std::vector<bool> valid;           // by point index: validated and accepted, so that it may run
  std::deque<FinishedRun> finished;  // runs not yet taken by the GIL's thread
  std::vector<std::exception_ptr> errors;  // by task: a value's validation, then its run
  bool over = false;                       // every worker has stopped
};

// Runs the sweep's 2n tasks on `jobs` threads: the n validations first, in order, then the n
// runs, so that a thread with no value left to validate starts a run while the others still
// validate theirs. A refused value stops the runs (those in progress stop at once), and the
// sweep reports the first refused value by index, as one validated after another would.
class SweepTasks {
 public:
  SweepTasks(std::vector<SweepPoint>& points, const SweepOptions& options,
             const ScenarioSource& source, const std::vector<Override>& overrides,
             SweepFolder* folder, std::vector<SweepRunSummary>& summaries,
             const StopToken& interrupt, StopSource& cancel, SweepBoard& board)
      : points_(points),
        options_(options),
        load_(loader_of(source)),
        overrides_(overrides),
        folder_(folder),
        summaries_(summaries),
        interrupt_(interrupt),
        cancel_(cancel),
        runs_(cancel.token()),
        board_(board),
        first_refused_(points.size()) {}

  void run_all() {
    const std::size_t n = points_.size();
    try {
      parallel_for(2 * n, options_.jobs, [&](std::size_t task) {
        try {
          if (task < n) {
            validate(task);
          } else {
            run(task - n);
          }
        } catch (const Interrupted&) {
          throw;
        } catch (...) {
          {
            const std::lock_guard lock(board_.mutex);
            board_.errors[task] = std::current_exception();
          }
          cancel_.request(SIGINT);
        }
      });
    } catch (...) {
      const std::lock_guard lock(board_.mutex);
      board_.errors.back() = std::current_exception();
    }
    const std::lock_guard lock(board_.mutex);
    board_.over = true;
    board_.changed.notify_all();
  }

 private:
  void validate(std::size_t index) {
    // Marked validated on every way out, for the run that waits for it.
    struct MarkValidated {
      SweepBoard& board;
      std::size_t index;
      MarkValidated(SweepBoard& b, std::size_t i) : board(b), index(i) {}
      MarkValidated(const MarkValidated&) = delete;
      MarkValidated& operator=(const MarkValidated&) = delete;
      ~MarkValidated() {
        const std::lock_guard lock(board.mutex);
        board.validated[index] = true;
        board.changed.notify_all();
      }
    } mark{board_, index};
    // Past a refused value no other can be the first refused.
    if (index > first_refused_.load()) return;
    interrupt_.throw_if_stopped();
    try {
      validate_sweep_point(load_, overrides_, options_, points_[index], interrupt_);
      const std::lock_guard lock(board_.mutex);
      board_.valid[index] = true;
    } catch (const Interrupted&) {
      throw;
    } catch (...) {
      {
        const std::lock_guard lock(board_.mutex);
        board_.errors[index] = std::current_exception();
      }
      for (std::size_t seen = first_refused_.load();
           index < seen && !first_refused_.compare_exchange_weak(seen, index);) {
      }
      cancel_.request(SIGINT);
    }
  }

  void run(std::size_t index) {
    {
      // Its validation was taken before any run: it is done or under way on another thread.
      std::unique_lock lock(board_.mutex);
      board_.changed.wait(lock, [&] { return board_.validated[index]; });
      // Refused, or skipped past a refused value: never run, whatever the stop says yet.
      if (!board_.valid[index]) return;
    }
    runs_.throw_if_stopped();
    const SweepPoint& point = points_[index];
    ScenarioRun run = run_scenario(point.scenario, options_.plants, false, runs_);
    if (folder_ != nullptr) {
      write_sweep_run(folder_->path(), point, run, runs_);
      summaries_[index] = summarise_sweep_run(run);
    }
    RunTables tables = run_tables(point.scenario, run);
    const std::lock_guard lock(board_.mutex);
    board_.finished.push_back({index, std::move(tables)});
    board_.changed.notify_all();
  }

  std::vector<SweepPoint>& points_;
  const SweepOptions& options_;
  const ScenarioLoader load_;
  const std::vector<Override>& overrides_;
  SweepFolder* folder_;
  std::vector<SweepRunSummary>& summaries_;
  const StopToken interrupt_;
  StopSource& cancel_;
  const StopToken runs_;
  SweepBoard& board_;
  std::atomic<std::size_t> first_refused_;
};

// wmr.sweep without a Python controller: every run on native threads, the GIL released but
// for turning each finished run into numpy arrays on this thread while the others go on.
// Returns (value, folder, scenario, run dict) per value, in order.
py::list sweep(const LoadedScenario& loaded, const std::string& param,
               const std::vector<std::string>& values, const std::vector<std::string>& plant_words,
               unsigned jobs, std::optional<std::uint64_t> interrupts_since,
               const std::optional<std::string>& out, bool plots) {
  const SweepOptions options = sweep_options(param, values, plant_words, jobs);
  std::vector<SweepPoint> points = plan_sweep(options);
  const std::size_t n = points.size();
  const ActiveCall active;
  InterruptWatch watch(interrupts_since);
  if (watch.raise_if_any()) throw py::error_already_set();
  StopSource interrupt;
  StopSource cancel(interrupt.token());
  std::optional<SweepFolder> folder;
  if (out) folder.emplace(fs::path(*out), *loaded.scenario, points, interrupt.token());
  std::vector<SweepRunSummary> summaries(n);
  SweepBoard board;
  board.validated.assign(n, false);
  board.valid.assign(n, false);
  board.errors.resize(2 * n + 1);
  std::thread pool([&] {
    SweepTasks(points, options, loaded.source, loaded.scenario->overrides,
               folder ? &*folder : nullptr, summaries, interrupt.token(), cancel, board)
        .run_all();
  });
  // The pool is stopped and joined on every way out, as watched() does for one run.
  const StopAndJoin stop_and_join{interrupt, pool};

  std::vector<py::object> dicts(n);
  for (bool over = false; !over;) {
    std::deque<FinishedRun> ready;
    without_gil([&] {
      std::unique_lock lock(board.mutex);
      board.changed.wait_for(lock, kSignalPoll,
                             [&] { return !board.finished.empty() || board.over; });
      ready.swap(board.finished);
      over = board.over;
    });
    for (FinishedRun& f : ready) dicts[f.index] = run_dict(std::move(f.run));
    if (!over && watch.raise_if_any()) {
      py::error_already_set raised;  // held while the finished runs are kept
      interrupt.request(SIGINT);
      without_gil([&] { pool.join(); });
      // Kept for a Ctrl-C only: a SystemExit at the interpreter's exit, or a handler's own
      // exception, leaves nothing, as before.
      if (folder && raised.matches(PyExc_KeyboardInterrupt)) {
        keep_and_warn(*folder, points, summaries, options);
      }
      throw raised;
    }
  }
  pool.join();
  for (const std::exception_ptr& error : board.errors) {
    if (error) std::rethrow_exception(error);
  }
  if (folder) {
    // Watched as the runs were: a Ctrl-C while sweep.csv and the plots are written, or before
    // the commit's swap, stops it (the folder's stop is `interrupt`'s) and commits nothing.
    warn_if(watched_on<std::string>(watch, interrupt, [&](const StopToken& stop) {
      return folder->finish(points, summaries, options, plots, stop);
    }));
  }
  py::list out_list;
  for (std::size_t i = 0; i < n; ++i) {
    LoadedScenario scenario{std::make_shared<const Scenario>(std::move(points[i].scenario)),
                            loaded.source};
    out_list.append(
        py::make_tuple(points[i].values.front(), points[i].folder, std::move(scenario), dicts[i]));
  }
  return out_list;
}

nlohmann::json fields_json(const std::vector<MetricField>& fields) {
  nlohmann::json out = nlohmann::json::array();
  for (const MetricField& f : fields) {
    // JSON has no NaN: an absent figure travels as null.
    out.push_back({f.name, f.unit, std::isfinite(f.value) ? nlohmann::json(f.value) : nullptr});
  }
  return out;
}

std::vector<MetricField> fields_of(const nlohmann::json& json) {
  std::vector<MetricField> out;
  for (const nlohmann::json& f : json) {
    out.push_back({f.at(0).get<std::string>(), f.at(1).get<std::string>(),
                   f.at(2).is_null() ? std::nan("") : f.at(2).get<double>()});
  }
  return out;
}

// A run's sweep-table summary as text, for a run made in another process (an executor's).
std::string summary_text(const SweepRunSummary& summary) {
  nlohmann::json out;
  for (const auto& [name, fields] : summary.plants)
    out["plants"].push_back({name, fields_json(fields)});
  out["gaps"] = nlohmann::json::array();
  for (const auto& [name, fields] : summary.gaps)
    out["gaps"].push_back({name, fields_json(fields)});
  out["failed"] = summary.failed;
  out["warned"] = summary.warned;
  return out.dump();
}

SweepRunSummary summary_of(const std::string& text) {
  const nlohmann::json json = nlohmann::json::parse(text);
  SweepRunSummary summary;
  for (const nlohmann::json& p : json.at("plants")) {
    summary.plants.emplace_back(p.at(0).get<std::string>(), fields_of(p.at(1)));
  }
  for (const nlohmann::json& g : json.at("gaps")) {
    summary.gaps.emplace_back(g.at(0).get<std::string>(), fields_of(g.at(1)));
  }
  summary.failed = json.at("failed").get<bool>();
  summary.warned = json.at("warned").get<bool>();
  summary.finished = true;
  return summary;
}

// A sweep whose runs an executor makes (wmr.sweep(..., executor=)): every value validated here
// first, on this process's threads, and the output folder staged; each task then loads its
// scenario again where it runs, and the summaries come back for sweep.csv and the commit.
class SweepPlan {
 public:
  SweepPlan(const LoadedScenario& loaded, const std::string& param,
            const std::vector<std::string>& values, const std::vector<std::string>& plant_words,
            unsigned jobs, const std::optional<std::string>& out)
      : source_(loaded.source),
        plant_words_(plant_words),
        options_(sweep_options(param, values, plant_words, jobs)) {
    // The scenario file is read once, here, and its text goes to the workers: an edit to the
    // file during a long sweep changes no run. Each run records the file by the name it was
    // given here, as the command line would.
    if (!source_.file.empty()) {
      shown_file_ = source_.file;
      const fs::path found = find_scenario(source_.file);
      source_.text = read_scenario_text(found);
      source_.display_name = found.string();
      source_.base_dir = fs::absolute(found).parent_path();
      source_.file.clear();
    }
    // A worker may run in another folder: it resolves the scenario's paths from an absolute one.
    if (!source_.base_dir.empty()) source_.base_dir = fs::absolute(source_.base_dir);
    const ActiveCall active;
    InterruptWatch watch;
    points_ = watched<std::vector<SweepPoint>>(watch, [&](const StopToken& stop) {
      return prepare_sweep(loader_of(source_), loaded.scenario->overrides, options_, stop);
    });
    if (out) folder_.emplace(fs::path(*out), *loaded.scenario, points_, interrupt_.token());
  }

  // One picklable task per value: what sweep_task needs to make its run where it runs.
  py::list tasks() const {
    py::list out;
    for (const SweepPoint& p : points_) {
      py::dict task;
      task["source"] = py::make_tuple(source_.file.string(), source_.text, source_.display_name,
                                      source_.base_dir.string());
      task["shown_file"] = shown_file_.string();
      task["overrides"] = triples_of(p.scenario.overrides);
      task["plants"] = plant_words_;
      task["dir"] = folder_ ? py::object(py::str(folder_->path().string())) : py::none();
      task["folder"] = p.folder;
      out.append(task);
    }
    return out;
  }

  // After a Ctrl-C, once no task writes into the output folder any more: keeps the runs that
  // finished (`summaries` per value, None for one that did not) as the command line does.
  // Returns what became of them, or "" without an output folder.
  std::string keep(const std::vector<std::optional<std::string>>& summaries) {
    if (!folder_) return "";
    if (summaries.size() != points_.size()) {
      throw py::value_error("keep: one summary or None per value, in order");
    }
    std::vector<SweepRunSummary> parsed(points_.size());
    for (std::size_t i = 0; i < summaries.size(); ++i) {
      if (summaries[i]) parsed[i] = summary_of(*summaries[i]);
    }
    const ActiveCall active;
    std::string note =
        without_gil([&] { return folder_->keep_interrupted(points_, parsed, options_); });
    without_gil([&] { folder_.reset(); });
    return note;
  }

  // Removes the staged output folder, once no task writes into it any more.
  void abandon() {
    without_gil([&] { folder_.reset(); });
  }

  // (value, folder, scenario) per value, in order.
  py::list points() const {
    py::list out;
    for (const SweepPoint& p : points_) {
      out.append(
          py::make_tuple(p.values.front(), p.folder,
                         LoadedScenario{std::make_shared<const Scenario>(p.scenario), source_}));
    }
    return out;
  }

  // With an output folder: sweep.csv, sweep.md and the plots from the runs' summaries (in the
  // points' order), then the commit. Returns what kept the plots from being drawn, or "".
  std::string finish(const std::vector<std::string>& summaries, bool plots) {
    if (!folder_) return "";
    if (summaries.size() != points_.size()) {
      throw py::value_error("finish: one summary per value, in order");
    }
    std::vector<SweepRunSummary> parsed;
    parsed.reserve(summaries.size());
    for (const std::string& text : summaries) parsed.push_back(summary_of(text));
    const ActiveCall active;
    InterruptWatch watch;
    std::string problem = watched_on<std::string>(watch, interrupt_, [&](const StopToken& stop) {
      return folder_->finish(points_, parsed, options_, plots, stop);
    });
    folder_.reset();
    return problem;
  }

 private:
  StopSource interrupt_;  // the output folder's stop: a Ctrl-C while it is finished
  ScenarioSource source_;
  fs::path shown_file_;  // the scenario file as it was given
  std::vector<std::string> plant_words_;
  SweepOptions options_;
  std::vector<SweepPoint> points_;
  std::optional<SweepFolder> folder_;
};

// One run of an executor's sweep, in whichever process the executor runs it: (run dict,
// summary text). With a folder, the run's files go to <dir>/<folder>/ as `wmr sweep` writes
// them (on a cluster, `dir` must be on a file system every worker sees).
py::tuple sweep_task(const py::dict& task, const py::object& controller, bool give_path,
                     bool give_plant) {
  const auto source_parts =
      task["source"].cast<std::tuple<std::string, std::string, std::string, std::string>>();
  const ScenarioSource source{std::get<0>(source_parts), std::get<1>(source_parts),
                              std::get<2>(source_parts), std::get<3>(source_parts)};
  const std::vector<Override> overrides = overrides_of(task["overrides"].cast<OverrideTriples>());
  const std::vector<std::string> plants =
      parse_plant_names(task["plants"].cast<std::vector<std::string>>());
  const std::optional<std::string> dir = task["dir"].cast<std::optional<std::string>>();
  SweepPoint point;
  point.folder = task["folder"].cast<std::string>();
  point.scenario = load_from(source, overrides);
  if (const auto shown = task["shown_file"].cast<std::string>(); !shown.empty()) {
    point.scenario.source = shown;
  }
  check_run_budget(point.scenario, plants);
  const ActiveCall active;
  InterruptWatch watch;
  const auto made = [&](const StopToken& stop, const ControllerFactory& make) {
    check_plants_build(point.scenario, plants, stop);
    ScenarioRun run = run_scenario(point.scenario, plants, false, stop, {}, make);
    if (dir) write_sweep_run(fs::path(*dir), point, run, stop);
    return run;
  };
  ScenarioRun run;
  if (controller.is_none()) {
    run = watched<ScenarioRun>(watch, [&](const StopToken& stop) { return made(stop, {}); });
  } else {
    // As wmr.run with a Python controller: on this thread, which takes the GIL at each step.
    const PythonControllerRuns own(controller, point.scenario, watch, give_path, give_plant);
    run = without_gil([&] { return made({}, own.factory()); });
  }
  return py::make_tuple(run_dict(point.scenario, run), summary_text(summarise_sweep_run(run)));
}

}  // namespace

void bind_sweep(py::module_& m) {
  py::class_<SweepPlan>(m, "SweepPlan")
      .def(py::init<const LoadedScenario&, const std::string&, const std::vector<std::string>&,
                    const std::vector<std::string>&, unsigned, const std::optional<std::string>&>(),
           py::arg("scenario"), py::arg("param"), py::arg("values"), py::arg("plants"),
           py::arg("jobs"), py::arg("out") = py::none())
      .def("tasks", &SweepPlan::tasks)
      .def("points", &SweepPlan::points)
      .def("finish", &SweepPlan::finish, py::arg("summaries"), py::arg("plots") = true)
      .def("keep", &SweepPlan::keep, py::arg("summaries"))
      .def("abandon", &SweepPlan::abandon);
  m.def("sweep_task", &sweep_task, py::arg("task"), py::arg("controller") = py::none(),
        py::arg("give_path") = false, py::arg("give_plant") = false);
  m.def("sweep", &sweep, py::arg("scenario"), py::arg("param"), py::arg("values"),
        py::arg("plants"), py::arg("jobs"), py::arg("interrupts_since") = py::none(),
        py::arg("out") = py::none(), py::arg("plots") = true);
}

}  // namespace wmr
