#include "sim/effort_metrics.hpp"

#include <cmath>

#include "sim/metrics.hpp"

namespace wmr {

namespace {

// The sign a wheel speed holds: +1, -1, or the previous one inside the dead band.
int held_sign(double speed, int previous) {
  if (speed > kReversalDeadBand) return 1;
  if (speed < -kReversalDeadBand) return -1;
  return previous;
}

}  // namespace

EffortMetrics effort_metrics(const RunLog& log, double from) {
  double sum_sq_acceleration = 0.0;
  std::size_t accelerations = 0;
  std::size_t rows = 0;
  std::size_t limited = 0;
  std::size_t reversals = 0;
  int sign_right = 0;  // 0: no sign seen yet
  int sign_left = 0;
  const LogRow* previous = nullptr;
  for (const LogRow& row : log.rows) {
    if (row.t < from) continue;
    ++rows;
    limited += row.command.limited();
    const WheelSpeeds& w = row.command.wheels;
    const int right = held_sign(w.right, sign_right);
    const int left = held_sign(w.left, sign_left);
    reversals += (sign_right != 0 && right != sign_right) + (sign_left != 0 && left != sign_left);
    sign_right = right;
    sign_left = left;
    if (previous && row.t > previous->t) {
      const double dt = row.t - previous->t;
      const double right_rate = (w.right - previous->command.wheels.right) / dt;
      const double left_rate = (w.left - previous->command.wheels.left) / dt;
      sum_sq_acceleration += right_rate * right_rate + left_rate * left_rate;
      accelerations += 2;
    }
    previous = &row;
  }
  EffortMetrics m;
  m.rms_wheel_acceleration =
      accelerations ? std::sqrt(sum_sq_acceleration / static_cast<double>(accelerations)) : kAbsent;
  m.wheel_reversals = reversals;
  m.saturation_share = rows ? static_cast<double>(limited) / static_cast<double>(rows) : kAbsent;
  return m;
}

}  // namespace wmr
