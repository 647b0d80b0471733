// Timing for the benchmarks that compare two pieces of work on a shared, loaded machine: CPU
// time of the benchmark's own thread (wall time would count the time spent waiting for a
// core), both sides measured in every iteration in alternating order (so that neither always
// runs first, on a warm cache or before a neighbour's burst), and the median of the per-pair
// ratios (one slow pair moves a mean, not a median).
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <string>
#include <vector>

namespace wmr::bench {

inline double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

inline double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Wall and CPU seconds of one piece of work.
struct Seconds {
  double wall = 0.0;
  double cpu = 0.0;
};

template <class Work>
Seconds seconds_of(Work&& work) {
  const double wall_start = wall_seconds();
  const double cpu_start = thread_cpu_seconds();
  work();
  return {wall_seconds() - wall_start, thread_cpu_seconds() - cpu_start};
}

inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (values.size() % 2 == 1) return *middle;
  return 0.5 * (*middle + *std::max_element(values.begin(), middle));
}

// The CPU seconds of a measured piece and of its baseline in each pair, and what the
// benchmark reports of them.
class PairedRatio {
 public:
  // Times `measured` and `baseline` once each, the measured one first in even pairs.
  template <class Measured, class Baseline>
  void time_pair(Measured&& measured, Baseline&& baseline) {
    double a = 0.0;
    double b = 0.0;
    if (measured_.size() % 2 == 0) {
      a = seconds_of(measured).cpu;
      b = seconds_of(baseline).cpu;
    } else {
      b = seconds_of(baseline).cpu;
      a = seconds_of(measured).cpu;
    }
    measured_.push_back(a);
    baseline_.push_back(b);
  }

  // `<ratio>` (the median of measured / baseline over the pairs), its smallest and largest
  // pair, and the median CPU milliseconds of each side.
  void report(benchmark::State& state, const std::string& ratio, const std::string& measured_ms,
              const std::string& baseline_ms) const {
    if (measured_.empty()) return;
    std::vector<double> ratios;
    for (std::size_t i = 0; i < measured_.size(); ++i) {
      ratios.push_back(measured_[i] / baseline_[i]);
    }
    state.counters[ratio] = median(ratios);
    state.counters[ratio + "_min"] = *std::min_element(ratios.begin(), ratios.end());
    state.counters[ratio + "_max"] = *std::max_element(ratios.begin(), ratios.end());
    state.counters[measured_ms] = 1e3 * median(measured_);
    state.counters[baseline_ms] = 1e3 * median(baseline_);
    state.counters["pairs"] = static_cast<double>(ratios.size());
  }

 private:
  std::vector<double> measured_;
  std::vector<double> baseline_;
};

}  // namespace wmr::bench
