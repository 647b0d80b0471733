#pragma once

#include <vector>

#include "trajectory/trajectory.hpp"

namespace wmr {

/// Interpolates sampled carrot positions with a piecewise cubic Hermite curve.
///
/// The tangent at an interior sample is the derivative of the parabola through it and its two
/// neighbours (exact for quadratic motion, and correct for uneven spacing); at the two ends it
/// is the derivative of the parabola through the three end samples, or the secant when there
/// are only two. Position and velocity are therefore continuous, and the velocity is the exact
/// derivative of the interpolated position. Before the first sample time and after the last,
/// the carrot rests at the end sample with zero velocity.
class SamplesTrajectory final : public Trajectory {
 public:
  /// `params` must hold at least two samples at strictly increasing, finite times.
  explicit SamplesTrajectory(const SamplesParams& params);
  ReferenceSample at(double t) const override;

 private:
  std::vector<double> t_;
  std::vector<Vec2> position_;
  std::vector<Vec2> tangent_;  // [m/s]
};

}  // namespace wmr
