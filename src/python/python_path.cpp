#include "python/python_path.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/format.hpp"

namespace wmr {

namespace {

// Halvings of the nearest-point refinement: 64 take any bracket of path time past a
// double's resolution (the loop also stops once a halving no longer moves).
constexpr int kBisections = 64;

double speed_at(const Trajectory& trajectory, double t) { return trajectory.at(t).velocity.norm(); }

}  // namespace

double reference_heading(const ReferenceSample& sample) {
  if (sample.velocity.norm() <= kStandingSpeed) return std::numeric_limits<double>::quiet_NaN();
  return std::atan2(sample.velocity.y(), sample.velocity.x());
}

double reference_curvature(const ReferenceSample& sample) {
  const double speed = sample.velocity.norm();
  if (speed <= kStandingSpeed) return std::numeric_limits<double>::quiet_NaN();
  const Vec2& v = sample.velocity;
  const Vec2& a = sample.acceleration;
  return (v.x() * a.y() - v.y() * a.x()) / (speed * speed * speed);
}

PythonPath::PythonPath(std::shared_ptr<const Trajectory> trajectory, double duration)
    : trajectory_(std::move(trajectory)), duration_(duration), arc_table_{0.0} {}

void PythonPath::check_time(double t, const char* what) const {
  if (!std::isfinite(t) || t < 0.0 || t > kMaxPathTime) {
    throw std::invalid_argument(
        std::string(what) + " = " + format_number(t) +
        " s: the path is defined for 0 <= t <= " + format_number(kMaxPathTime) + " s");
  }
}

ReferenceSample PythonPath::at(double t) const {
  check_time(t, "t");
  return trajectory_->at(t);
}

double PythonPath::arc_length(double t, const Interrupted& interrupted) {
  check_time(t, "t");
  const auto whole = static_cast<std::size_t>(std::floor(t / kArcStep));
  // Simpson's rule over [t0, t1]: exact for a speed that is a cubic in t.
  const auto simpson = [&](double t0, double t1) {
    return (t1 - t0) / 6.0 *
           (speed_at(*trajectory_, t0) + 4.0 * speed_at(*trajectory_, 0.5 * (t0 + t1)) +
            speed_at(*trajectory_, t1));
  };
  while (arc_table_.size() <= whole) {
    const std::size_t k = arc_table_.size() - 1;
    check_interrupt(k, interrupted);
    arc_table_.push_back(arc_table_.back() + simpson(static_cast<double>(k) * kArcStep,
                                                     static_cast<double>(k + 1) * kArcStep));
  }
  const double start = static_cast<double>(whole) * kArcStep;
  return arc_table_[whole] + (t > start ? simpson(start, t) : 0.0);
}

std::vector<double> PythonPath::sample_times(double t_from, double t_to, double step,
                                             const Interrupted& interrupted) const {
  check_time(t_from, "t_from");
  check_time(t_to, "t_to");
  if (t_to < t_from) {
    throw std::invalid_argument("t_to = " + format_number(t_to) +
                                " s is before t_from = " + format_number(t_from) + " s");
  }
  if (!std::isfinite(step) || step <= 0.0) {
    throw std::invalid_argument("step = " + format_number(step) + " s: give a step > 0");
  }
  const double count = std::floor((t_to - t_from) / step) + 1.0;
  if (count > static_cast<double>(kMaxPathSamples)) {
    throw std::invalid_argument("a step of " + format_number(step) + " s over " +
                                format_number(t_to - t_from) + " s takes more than " +
                                std::to_string(kMaxPathSamples) + " samples");
  }
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(count) + 1);
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
    check_interrupt(i, interrupted);
    const double t = t_from + static_cast<double>(i) * step;
    if (t > t_to) break;
    times.push_back(t);
  }
  if (times.empty() || times.back() < t_to) times.push_back(t_to);
  return times;
}

NearestPathPoint PythonPath::nearest(const Vec2& point, double t_from, double t_to, double step,
                                     const Interrupted& interrupted) {
  const std::vector<double> times = sample_times(t_from, t_to, step, interrupted);
  const auto distance_sq = [&](double t) {
    return (trajectory_->at(t).position - point).squaredNorm();
  };
  std::size_t best = 0;
  double best_sq = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < times.size(); ++i) {
    check_interrupt(i, interrupted);
    const double d_sq = distance_sq(times[i]);
    if (d_sq < best_sq) {
      best_sq = d_sq;
      best = i;
    }
  }
  // Where the path is smooth the nearest point lies between the best sample's neighbours,
  // where the distance's slope (p(t) - point) . p'(t) changes sign: bisected on that sign, it
  // is found to the last bits of t (a search on the distance itself stalls at sqrt(epsilon),
  // where the distance is flat). A corner, where the slope jumps across zero, is found too.
  const auto slope = [&](double at_t) {
    const ReferenceSample sample = trajectory_->at(at_t);
    return (sample.position - point).dot(sample.velocity);
  };
  double low = times[best > 0 ? best - 1 : 0];
  double high = times[best + 1 < times.size() ? best + 1 : best];
  double t = times[best];
  if (slope(low) < 0.0 && slope(high) > 0.0) {
    for (int i = 0; i < kBisections; ++i) {
      const double middle = 0.5 * (low + high);
      if (middle <= low || middle >= high) break;
      (slope(middle) < 0.0 ? low : high) = middle;
    }
    for (const double candidate : {low, high}) {
      const double d_sq = distance_sq(candidate);
      if (d_sq < best_sq) {
        best_sq = d_sq;
        t = candidate;
      }
    }
  }
  const ReferenceSample there = trajectory_->at(t);
  NearestPathPoint out;
  out.t = t;
  out.position = there.position;
  out.distance = std::sqrt(best_sq);
  out.arc_length = arc_length(t, interrupted);
  out.heading = reference_heading(there);
  out.curvature = reference_curvature(there);
  const Vec2 offset = point - there.position;
  const double speed = there.velocity.norm();
  out.cross_track =
      speed > kStandingSpeed
          ? (there.velocity.x() * offset.y() - there.velocity.y() * offset.x()) / speed
          : out.distance;
  return out;
}

}  // namespace wmr
