// wmr_soak: one hour of simulated time on the Bullet plant, with the checks that a long sweep
// relies on. Not a timed test: it reports figures and exits 1 when a check fails.
//
//   build/release/bench/wmr_soak [--duration S] [--scenario FILE]
//
// The trajectory is the scenario's `mixed` path (default scenarios/mixed.yaml, the paper's
// Fig. 6) with its segments repeated until they cover the duration, so the robot meets a
// sharp corner every 10 s for the whole hour. Rows are streamed, not kept, so that memory
// measures the plant and the loop alone.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "control/controller_spec.hpp"
#include "core/format.hpp"
#include "experiment/run.hpp"
#include "plant/bullet/bullet_plant.hpp"
#include "scenario/load.hpp"
#include "sim/simulation.hpp"
#include "trajectory/polyline.hpp"

namespace wmr {
namespace {

// [MB], resident memory now, from /proc (pages times the page size).
double resident_mb() {
  std::ifstream statm("/proc/self/statm");
  long long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / 1e6;
}

// Per window of simulated time: the figures each check compares across the hour.
struct Window {
  double resident_mb = 0.0;
  double max_height_change = 0.0;  // [m], |z - z at t = 0|
  double max_energy = 0.0;         // [J]
  double mean_energy = 0.0;        // [J]
  double max_cross_track = 0.0;    // [m]
  double max_abs_e_l = 0.0;        // [m]
  std::size_t rows = 0;
};

class SoakSink final : public RowSink {
 public:
  SoakSink(const Polyline& path, const std::vector<std::string>& names, double window_length,
           std::size_t window_count)
      : path_(path), window_length_(window_length), window_count_(window_count) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == "z") z_ = i;
      if (names[i] == "kinetic_energy") energy_ = i;
    }
  }

  void row(const LogRow& row, std::span<const double> extras, const Plant&) override {
    if (row.t == 0.0) rest_height_ = extras[z_];
    // The last row, at t = duration, belongs to the last window.
    const auto index =
        std::min(static_cast<std::size_t>(row.t / window_length_), window_count_ - 1);
    if (index >= windows_.size()) {
      if (!windows_.empty()) finish(windows_.back());
      windows_.resize(index + 1);
    }
    Window& w = windows_[index];
    const double values[] = {row.pose.x, row.pose.y, row.pose.theta, row.command.wheels.right,
                             row.command.wheels.left};
    for (const double v : values) all_finite_ &= std::isfinite(v);
    for (const double v : extras) all_finite_ &= std::isfinite(v);
    w.max_height_change = std::max(w.max_height_change, std::abs(extras[z_] - rest_height_));
    w.max_energy = std::max(w.max_energy, extras[energy_]);
    w.mean_energy += extras[energy_];
    w.max_cross_track = std::max(w.max_cross_track, path_.distance(row.pose.position()));
    w.max_abs_e_l = std::max(w.max_abs_e_l, std::abs(row.command.errors.e_l));
    ++w.rows;
  }

  std::vector<Window>& windows() {
    if (!windows_.empty() && windows_.back().resident_mb == 0.0) finish(windows_.back());
    return windows_;
  }
  bool all_finite() const { return all_finite_; }

 private:
  static void finish(Window& w) {
    w.resident_mb = resident_mb();
    if (w.rows) w.mean_energy /= static_cast<double>(w.rows);
  }

  const Polyline& path_;
  double window_length_;
  std::size_t window_count_;
  std::size_t z_ = 0, energy_ = 0;
  double rest_height_ = 0.0;
  bool all_finite_ = true;
  std::vector<Window> windows_;
};

bool check(const char* what, bool ok, const std::string& figures) {
  std::cout << (ok ? "PASS  " : "FAIL  ") << what << ": " << figures << "\n";
  return ok;
}

constexpr int kWindows = 10;  // the hour is judged window by window

int soak(int argc, char** argv) {
  double duration = 3600.0;  // [s]
  std::string file = std::string(WMR_SOURCE_DIR) + "/scenarios/mixed.yaml";
  if (argc % 2 == 0) {
    std::cerr << "usage: wmr_soak [--duration S] [--scenario FILE]\n";
    return 2;
  }
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--duration") {
      duration = std::atof(argv[i + 1]);
    } else if (flag == "--scenario") {
      file = argv[i + 1];
    } else {
      std::cerr << "usage: wmr_soak [--duration S] [--scenario FILE]\n";
      return 2;
    }
  }
  Scenario scenario = load_scenario(file);
  auto* mixed = std::get_if<MixedParams>(&scenario.trajectory);
  if (!mixed) {
    std::cerr << "wmr_soak: " << file << ": the soak repeats a `mixed` trajectory\n";
    return 2;
  }
  double period = 0.0;
  for (const MixedSegment& s : mixed->segments) period += s.duration;
  // Each of the ten windows must hold a whole lap, or their energies are not comparable.
  if (!(duration >= kWindows * period)) {
    std::cerr << "wmr_soak: --duration must be at least " << kWindows * period
              << " s: ten laps of the path, one per window\n";
    return 2;
  }
  const std::vector<MixedSegment> lap = mixed->segments;
  while (period < duration) {
    mixed->segments.insert(mixed->segments.end(), lap.begin(), lap.end());
    for (const MixedSegment& s : lap) period += s.duration;
  }
  scenario.timing.duration = duration;

  const auto trajectory = make_trajectory(scenario.trajectory);
  const auto controller =
      make_controller(scenario.controller, scenario.controller_geometry, *trajectory);
  BulletPlant plant(*scenario.model, scenario.physics, scenario.controller_geometry);
  const Polyline path = Polyline::sample(*trajectory, duration, scenario.timing.dt / 4);
  SoakSink sink(path, plant.extra_channel_names(), duration / kWindows, kWindows);
  const double start_mb = resident_mb();
  std::cout << "soak: " << scenario.name << " repeated for " << duration << " s of simulated time ("
            << std::llround(duration / scenario.physics.dt) << " physics steps), "
            << describe_controller(scenario.controller) << "\n";
  const auto failure = run_loop(*trajectory, *controller,
                                scenario.controller.command_settings(scenario.controller_geometry),
                                plant, scenario.initial_pose, scenario.timing, sink);
  std::vector<Window>& windows = sink.windows();

  std::cout << "window  resident[MB]  max|dz|[um]  max KE[J]  mean KE[J]  max cross-track[mm]  "
               "max|e_l|[mm]\n";
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const Window& w = windows[i];
    std::printf("%6zu  %12.1f  %11.1f  %9.3f  %10.4f  %19.1f  %12.1f\n", i, w.resident_mb,
                1e6 * w.max_height_change, w.max_energy, w.mean_energy, 1e3 * w.max_cross_track,
                1e3 * w.max_abs_e_l);
  }
  // The first window holds the start-up transient; the later ones must look like the second.
  const Window& early = windows.size() > 1 ? windows[1] : windows.front();
  double growth_mb = 0.0, worst_dz = 0.0, worst_energy = 0.0, worst_mean_ratio = 0.0;
  double worst_cross = 0.0, worst_e_l = 0.0;
  for (std::size_t i = 1; i < windows.size(); ++i) {
    const Window& w = windows[i];
    growth_mb = std::max(growth_mb, w.resident_mb - early.resident_mb);
    worst_dz = std::max(worst_dz, w.max_height_change);
    worst_energy = std::max(worst_energy, w.max_energy);
    worst_mean_ratio = std::max(worst_mean_ratio, w.mean_energy / early.mean_energy);
    worst_cross = std::max(worst_cross, w.max_cross_track);
    worst_e_l = std::max(worst_e_l, w.max_abs_e_l);
  }
  bool ok = true;
  ok &= check("the run completes", !failure, failure ? *failure : "no fault");
  ok &= check("no NaN or infinity", sink.all_finite(), "every logged value finite");
  ok &= check("memory stays flat", growth_mb < 1.0,
              "resident " + format_fixed(start_mb, 1) +
                  " MB before the run, growth after window 1: " + format_fixed(growth_mb, 2) +
                  " MB (limit 1 MB)");
  ok &= check("chassis height bounded", worst_dz < 0.01,
              "max |z - z0| " + format_fixed(1e6 * worst_dz, 1) + " um (limit 10 mm)");
  ok &= check("energy bounded", worst_energy < 10.0 && worst_mean_ratio < 1.5,
              "max kinetic energy " + format_fixed(worst_energy, 3) +
                  " J (limit 10 J); worst window mean / window 1 mean " +
                  format_fixed(worst_mean_ratio, 3) + " (limit 1.5)");
  ok &=
      check("tracking error bounded",
            worst_cross < 2.0 * early.max_cross_track + 0.01 &&
                worst_e_l < 2.0 * early.max_abs_e_l + 0.01,
            "max cross-track " + format_fixed(1e3 * worst_cross, 1) + " mm, max |e_l| " +
                format_fixed(1e3 * worst_e_l, 1) + " mm after window 1 (limits: twice window 1's " +
                format_fixed(1e3 * early.max_cross_track, 1) + " and " +
                format_fixed(1e3 * early.max_abs_e_l, 1) + " mm, plus 10 mm)");
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace wmr

int main(int argc, char** argv) {
  try {
    return wmr::soak(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "wmr_soak: " << e.what() << "\n";
    return 2;
  }
}
