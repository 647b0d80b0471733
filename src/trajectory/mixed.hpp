#pragma once

#include <vector>

#include "trajectory/trajectory.hpp"

namespace wmr {

/// Straight lines and arcs at constant speed, with instant corners between them.
class MixedTrajectory final : public Trajectory {
 public:
  explicit MixedTrajectory(const MixedParams& params);
  ReferenceSample at(double t) const override;

  /// Times [s] at which a corner makes the reference velocity jump in direction.
  const std::vector<double>& corner_times() const { return corner_times_; }

 private:
  // A timed piece: the carrot leaves `start` at `start_time` with `heading` and turns at
  // `turn_rate`. Corners are folded into the heading of the piece that follows them.
  struct Piece {
    double start_time;  // [s]
    Vec2 start;         // [m]
    double heading;     // [rad]
    double turn_rate;   // [rad/s]
    Vec2 direction;     // (cos, sin) of the start heading, computed once
  };
  double speed_;  // [m/s]
  std::vector<Piece> pieces_;
  std::vector<double> corner_times_;
};

}  // namespace wmr
