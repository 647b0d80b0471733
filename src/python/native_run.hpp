#pragma once

// What the native module's calls share: where a scenario's text comes from, the validated
// scenario behind wmr.Scenario, runs on a watched worker thread, and runs as Python dicts.

#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "core/stop.hpp"
#include "experiment/run.hpp"
#include "python/interrupts.hpp"
#include "python/python_controller.hpp"
#include "scenario/load.hpp"

namespace wmr {

/// Where the text of a scenario comes from, so that it can be validated again with more
/// overrides (a sweep's values, Scenario.with_set).
struct ScenarioSource {
  std::filesystem::path file;  // empty for text given in memory
  std::string text;
  std::string display_name;
  std::filesystem::path base_dir;
};

Scenario load_from(const ScenarioSource& source, const std::vector<Override>& overrides);

/// A validated scenario and where it came from: wmr.Scenario's native half.
struct LoadedScenario {
  std::shared_ptr<const Scenario> scenario;
  ScenarioSource source;
};

LoadedScenario load_with(const ScenarioSource& source, const std::vector<Override>& overrides);

/// (key, value, origin) triples, checked as the command line checks KEY=VALUE.
using OverrideTriples = std::vector<std::tuple<std::string, std::string, std::string>>;

std::vector<Override> overrides_of(const OverrideTriples& triples);
OverrideTriples triples_of(const std::vector<Override>& overrides);

/// Stops and joins `thread` on every way out of a scope, the forced unwind of a thread that the
/// shutting-down interpreter ends included: a joinable std::thread destroyed would abort.
class StopAndJoin {
 public:
  StopAndJoin(StopSource& source, std::thread& thread) : source_(source), thread_(thread) {}
  StopAndJoin(const StopAndJoin&) = delete;
  StopAndJoin& operator=(const StopAndJoin&) = delete;
  ~StopAndJoin() {
    if (!thread_.joinable()) return;
    source_.request(SIGINT);
    thread_.join();
  }

 private:
  StopSource& source_;
  std::thread& thread_;
};

/// How often the thread that waits for a run looks for Ctrl-C. A finished run is noticed at once.
inline constexpr std::chrono::milliseconds kSignalPoll{20};

/// Runs `work` on a worker thread with the GIL released, while this thread looks for Ctrl-C
/// every kSignalPoll (InterruptWatch: on any Python thread): on one, the work's stop token
/// fires, the worker unwinds, and KeyboardInterrupt propagates.
/// The same with the stop of `source`, which other work may share (an output folder staged
/// with its token stops at the same Ctrl-C).
template <class Result>
Result watched_on(InterruptWatch& watch, StopSource& source,
                  const std::function<Result(const StopToken&)>& work) {
  // A Ctrl-C already counted (since a sweep's start), or the interpreter exiting: no work.
  if (watch.raise_if_any()) throw pybind11::error_already_set();
  std::optional<Result> result;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::thread worker([&] {
    try {
      result.emplace(work(source.token()));
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    done = true;
    finished.notify_all();
  });
  const StopAndJoin stop_and_join{source, worker};
  for (;;) {
    const bool over = without_gil([&] {
      std::unique_lock lock(mutex);
      return finished.wait_for(lock, kSignalPoll, [&] { return done; });
    });
    if (over) break;
    if (watch.raise_if_any()) {
      source.request(SIGINT);
      without_gil([&] { worker.join(); });
      throw pybind11::error_already_set();
    }
  }
  worker.join();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

template <class Result>
Result watched(InterruptWatch& watch, const std::function<Result(const StopToken&)>& work) {
  StopSource source;
  return watched_on<Result>(watch, source, work);
}

/// What the runs of a Python controller need: the check that `controller` can be one (a
/// TypeError says what it must be), the path it may ask for (held here, for the runs), and the
/// factory of its PythonControllers. With the GIL held; the object outlives the runs.
class PythonControllerRuns {
 public:
  PythonControllerRuns(const pybind11::object& controller, const Scenario& scenario,
                       InterruptWatch& watch, bool give_path, bool give_plant);
  ControllerFactory factory() const;

 private:
  pybind11::handle target_;  // the caller's reference keeps it alive for the runs
  pybind11::object path_;    // one for every plant's run, with a trajectory of its own
  InterruptWatch& watch_;
  bool give_plant_;
};

/// A scenario's run as plain tables: its plants' logs by the CSV's column names, with the same
/// values, the gap of every pair, and summary.json's text. Made on any thread, without the
/// GIL, so that a sweep's threads do this part of the conversion too.
struct RunTables {
  struct Plant {
    std::string name;
    std::string engine;
    std::optional<std::string> failure;
    std::vector<std::string> names;            // the CSV's columns
    std::vector<std::vector<double>> columns;  // one per name
  };
  struct Gap {
    std::string a, b;                          // the pair's plants
    std::vector<double> t, position, heading;  // [s], [m], [rad]
  };
  std::vector<Plant> plants;
  std::vector<Gap> gaps;
  std::string summary_json;
};

RunTables run_tables(const Scenario& scenario, const ScenarioRun& run);

/// The run as the dict wmr.Result is made from: the tables as numpy arrays. With the GIL.
pybind11::dict run_dict(RunTables tables);
pybind11::dict run_dict(const Scenario& scenario, const ScenarioRun& run);

/// An output problem that is not an error (no gnuplot for the plots) as a Python warning, as
/// the command line prints it.
void warn_if(const std::string& problem);

}  // namespace wmr
