#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// The path point nearest to a point, with what a path-following law needs there.
struct NearestPathPoint {
  double t = 0.0;                // [s], the path's time parameter there
  Vec2 position = Vec2::Zero();  // [m]
  double distance = 0.0;         // [m], from the point asked about
  double cross_track = 0.0;      // [m], signed: positive when that point is left of the path
  double arc_length = 0.0;       // [m], of the path from t = 0 to here
  double heading = 0.0;          // [rad], of the path's direction of travel; NaN where it stands
  double curvature = 0.0;        // [1/m], positive turning left; NaN where the path stands
};

/// A run's reference as a Python controller explores it (wmr.Path): the carrot's position and
/// derivatives at any time, the path's arc length, and the point of the path nearest to a
/// point. It owns its trajectory, so that a controller may keep it past the run.
///
/// Every query that walks the path is bounded up front: at most kMaxPathSamples samples, and
/// times within [0, kMaxPathTime]. Calls come with the GIL held, one at a time, which is what
/// keeps the arc-length table's growth safe.
class PythonPath {
 public:
  /// The most samples one query may take (a polyline, a nearest-point search, the arc table).
  static constexpr std::size_t kMaxPathSamples = 10'000'000;
  /// [s]: the step of the arc-length table, and the default step of the path's samples.
  static constexpr double kArcStep = 0.01;
  /// [s]: the latest time a query may ask about (kMaxPathSamples arc-table steps).
  static constexpr double kMaxPathTime = 100'000.0;

  /// A query's `interrupted` is called every kInterruptCheck samples, and throws to stop it
  /// (the module's throws for Ctrl-C).
  using Interrupted = std::function<void()>;

  PythonPath(std::shared_ptr<const Trajectory> trajectory, double duration);

  double duration() const { return duration_; }
  std::optional<double> period() const { return trajectory_->period(); }

  /// The reference at `t` [s]. Throws std::invalid_argument for a t that is not finite, is
  /// negative or is past kMaxPathTime.
  ReferenceSample at(double t) const;

  /// The path's length [m] from t = 0 to `t`: the integral of the speed (Simpson's rule over
  /// kArcStep intervals, tabulated as queries reach further).
  double arc_length(double t, const Interrupted& interrupted = {});

  /// The times t_from, t_from + step, ... up to t_to, and t_to itself when the steps miss it.
  /// Throws std::invalid_argument for a window or step that is not valid or too fine.
  std::vector<double> sample_times(double t_from, double t_to, double step,
                                   const Interrupted& interrupted = {}) const;

  /// The point of the path over [t_from, t_to] nearest to `point`: the nearest of the samples
  /// every `step` [s], then refined to the nearest point between its neighbouring samples.
  NearestPathPoint nearest(const Vec2& point, double t_from, double t_to, double step,
                           const Interrupted& interrupted = {});

 private:
  static constexpr std::size_t kInterruptCheck = 1 << 16;

  void check_time(double t, const char* what) const;
  static void check_interrupt(std::size_t i, const Interrupted& interrupted) {
    if (interrupted && i % kInterruptCheck == kInterruptCheck - 1) interrupted();
  }

  std::shared_ptr<const Trajectory> trajectory_;
  double duration_;                // [s], the scenario's
  std::vector<double> arc_table_;  // [m], the arc length at k kArcStep
};

/// Heading [rad] and curvature [1/m] of a reference's motion; NaN both where it stands still.
double reference_heading(const ReferenceSample& sample);
double reference_curvature(const ReferenceSample& sample);

}  // namespace wmr
