// The cost of starting wmr as a process: `wmr --version`, and a 40 s kinematic run of the mixed
// scenario without plots. Each is measured for this build's binary and, when the environment
// names one in WMR_BASELINE_BINARY, for another binary in the same run (for example the
// release build of an earlier commit), so that the two can be compared side by side on this
// shared machine. Counters: peak_rss_kb, the largest resident set of the child, and cpu_ms,
// its user plus system time per start (both from wait4): on a loaded machine the wall time
// also counts the wait for a core, which the CPU time does not.
#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

extern char** environ;

namespace {

struct Child {
  int status = -1;
  long peak_rss_kb = 0;
  double cpu_ms = 0.0;
};

double milliseconds(const timeval& t) {
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_usec);
}

Child run(const std::string& binary, const std::vector<std::string>& args) {
  std::vector<char*> argv{const_cast<char*>(binary.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", 1, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", 1, 0);
  pid_t pid = 0;
  Child child;
  if (posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ) == 0) {
    rusage usage{};
    ::wait4(pid, &child.status, 0, &usage);
    child.peak_rss_kb = usage.ru_maxrss;
    child.cpu_ms = milliseconds(usage.ru_utime) + milliseconds(usage.ru_stime);
  }
  posix_spawn_file_actions_destroy(&actions);
  return child;
}

std::string binary_of(int which) {
  if (which == 0) return WMR_BINARY;
  const char* baseline = std::getenv("WMR_BASELINE_BINARY");
  return baseline ? baseline : "";
}

// `between` runs before each start, outside the timing (a fresh output folder).
void measure(
    benchmark::State& state, const std::vector<std::string>& args,
    const std::function<void()>& between = [] {}) {
  const std::string binary = binary_of(static_cast<int>(state.range(0)));
  if (binary.empty()) {
    state.SkipWithError("no baseline: set WMR_BASELINE_BINARY");
    return;
  }
  long peak = 0;
  double cpu_ms = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    between();
    state.ResumeTiming();
    const Child child = run(binary, args);
    if (child.status != 0) {
      state.SkipWithError("the binary failed");
      return;
    }
    peak = std::max(peak, child.peak_rss_kb);
    cpu_ms += child.cpu_ms;
  }
  state.counters["peak_rss_kb"] = static_cast<double>(peak);
  state.counters["cpu_ms"] = benchmark::Counter(cpu_ms, benchmark::Counter::kAvgIterations);
  state.SetLabel(state.range(0) == 0 ? "this build" : "baseline");
}

// Arg 0: this build's wmr; arg 1: the baseline.
void BM_StartVersion(benchmark::State& state) { measure(state, {"--version"}); }
BENCHMARK(BM_StartVersion)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The arguments of a 40 s kinematic run of the mixed scenario into `out`, without plots.
std::vector<std::string> kinematic_run_args(const std::filesystem::path& out) {
  return {"run",        std::string(WMR_SOURCE_DIR) + "/scenarios/mixed.yaml",
          "--plant",    "kinematic",
          "--no-plots", "-q",
          "--out",      out.string()};
}

// A first run into a folder that does not exist yet, and (Replacing) a rerun into the folder
// of the previous one, which wmr checks against its manifest before it replaces it.
void kinematic_run(benchmark::State& state, bool replacing) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("wmr_bench_start_" + std::to_string(state.range(0)));
  std::filesystem::remove_all(out);
  const std::vector<std::string> args = kinematic_run_args(out);
  if (replacing) {
    run(binary_of(static_cast<int>(state.range(0))), args);
    measure(state, args);
  } else {
    measure(state, args, [&] { std::filesystem::remove_all(out); });
  }
  std::filesystem::remove_all(out);
}
void BM_StartKinematicRun40s(benchmark::State& state) { kinematic_run(state, false); }
BENCHMARK(BM_StartKinematicRun40s)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_StartKinematicRun40sReplacing(benchmark::State& state) { kinematic_run(state, true); }
BENCHMARK(BM_StartKinematicRun40sReplacing)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Paired: each iteration starts this build's wmr and the baseline's once each, in turns (which
// goes first alternates), so that both see the same minute of this machine's drifting speed.
// The time is this build's; the counters give each side's mean wall time and their ratio.
void paired(benchmark::State& state, const std::vector<std::string>& args,
            const std::function<void()>& between) {
  const std::string ours = binary_of(0);
  const std::string theirs = binary_of(1);
  if (theirs.empty()) {
    state.SkipWithError("no baseline: set WMR_BASELINE_BINARY");
    return;
  }
  const auto wall_ms = [&](const std::string& binary) {
    between();
    const auto start = std::chrono::steady_clock::now();
    const Child child = run(binary, args);
    const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
    return child.status == 0 ? took.count() : -1.0;
  };
  double our_total = 0.0, their_total = 0.0;
  bool ours_first = true;
  for (auto _ : state) {
    double our_ms = 0.0, their_ms = 0.0;
    if (ours_first) {
      our_ms = wall_ms(ours);
      their_ms = wall_ms(theirs);
    } else {
      their_ms = wall_ms(theirs);
      our_ms = wall_ms(ours);
    }
    ours_first = !ours_first;
    if (our_ms < 0.0 || their_ms < 0.0) {
      state.SkipWithError("a binary failed");
      return;
    }
    our_total += our_ms;
    their_total += their_ms;
    state.SetIterationTime(our_ms * 1e-3);
  }
  const auto iterations = static_cast<double>(state.iterations());
  state.counters["this_ms"] = our_total / iterations;
  state.counters["baseline_ms"] = their_total / iterations;
  state.counters["ratio"] = our_total / their_total;
}

void BM_PairedVersion(benchmark::State& state) {
  paired(state, {"--version"}, [] {});
}
BENCHMARK(BM_PairedVersion)->Unit(benchmark::kMillisecond)->UseManualTime();

void BM_PairedKinematicRun40s(benchmark::State& state) {
  const auto out = std::filesystem::temp_directory_path() / "wmr_bench_start_paired";
  paired(state, kinematic_run_args(out), [&] { std::filesystem::remove_all(out); });
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_PairedKinematicRun40s)->Unit(benchmark::kMillisecond)->UseManualTime();

}  // namespace
