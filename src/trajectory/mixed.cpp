#include "trajectory/mixed.hpp"

#include <algorithm>
#include <cmath>

#include "core/diff_drive.hpp"

namespace wmr {

MixedTrajectory::MixedTrajectory(const MixedParams& params) : speed_(params.speed) {
  double time = 0.0;
  Vec2 position = params.start;
  double heading = params.heading;
  for (const MixedSegment& segment : params.segments) {
    if (segment.kind == MixedSegment::Kind::kCorner) {
      heading += segment.angle;
      corner_times_.push_back(time);
      continue;
    }
    const double turn_rate = segment.kind == MixedSegment::Kind::kArc ? segment.turn_rate : 0.0;
    pieces_.push_back({time, position, heading, turn_rate, {std::cos(heading), std::sin(heading)}});
    position = at(time + segment.duration).position;
    heading += turn_rate * segment.duration;  // kept unwrapped: only its cosine and sine matter
    time += segment.duration;
  }
  // Past the last segment the carrot goes on straight, so the reference is defined for all t.
  pieces_.push_back({time, position, heading, 0.0, {std::cos(heading), std::sin(heading)}});
}

ReferenceSample MixedTrajectory::at(double t) const {
  // Pieces are half-open [start, next start): at a corner time the new direction applies.
  auto next = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                               [](double time, const Piece& p) { return time < p.start_time; });
  const Piece& piece = next == pieces_.begin() ? pieces_.front() : *std::prev(next);
  const double elapsed = std::max(0.0, t - piece.start_time);
  // Below this turn rate the arc's radius v/w is so large that the arc formula's rounding
  // (about radius * 1e-16) would matter; the exact unicycle step has no 1/w.
  constexpr double kArcFormulaMinRate = 1e-6;  // [rad/s]
  if (piece.turn_rate == 0.0) {
    return {piece.start + speed_ * elapsed * piece.direction, speed_ * piece.direction,
            Vec2::Zero()};
  }
  if (std::abs(piece.turn_rate) < kArcFormulaMinRate) {
    const Pose2 end = integrate_unicycle({piece.start.x(), piece.start.y(), piece.heading},
                                         {speed_, piece.turn_rate}, elapsed);
    const Vec2 direction{std::cos(end.theta), std::sin(end.theta)};
    return {end.position(), speed_ * direction,
            speed_ * piece.turn_rate * Vec2{-direction.y(), direction.x()}};
  }
  // On a circle of signed radius v/w: p = start + (v/w) (sin h - sin h0, cos h0 - cos h).
  const double heading = piece.heading + piece.turn_rate * elapsed;
  const Vec2 direction{std::cos(heading), std::sin(heading)};
  const double radius = speed_ / piece.turn_rate;
  return {piece.start + radius * Vec2{direction.y() - piece.direction.y(),
                                      piece.direction.x() - direction.x()},
          speed_ * direction, speed_ * piece.turn_rate * Vec2{-direction.y(), direction.x()}};
}

}  // namespace wmr
