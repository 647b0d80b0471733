#pragma once

#include <cstddef>

#include "sim/run_log.hpp"

namespace wmr {

/// How hard and how smoothly a controller drives the wheels, read from its commanded wheel
/// speeds (after the wheel-speed limit), over the rows at or after `from` [s]. Two controllers
/// with the same error can differ here: one by steady wheels, the other by chattering ones.
struct EffortMetrics {
  // [rad/s^2], RMS over both wheels and every pair of successive rows of
  // (omega_{k+1} - omega_k) / (t_{k+1} - t_k); NaN with fewer than two rows.
  double rms_wheel_acceleration = 0.0;
  // Sign changes of either wheel's commanded speed, both wheels counted; a speed within
  // kReversalDeadBand of zero keeps the sign it had, so rounding noise at rest is no reversal.
  std::size_t wheel_reversals = 0;
  // Share of the rows where the wheel-speed limit scaled the command; NaN without rows.
  double saturation_share = 0.0;
};

/// [rad/s]: below this a wheel speed counts as zero for reversals.
inline constexpr double kReversalDeadBand = 1e-6;

EffortMetrics effort_metrics(const RunLog& log, double from);

}  // namespace wmr
