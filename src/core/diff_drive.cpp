#include "core/diff_drive.hpp"

#include <cmath>

#include "core/angles.hpp"

namespace wmr {

namespace {

// sin(u)/u. A controller step turns by |u| < 0.1 rad almost always, and there the Taylor
// series to u^8 is exact to double precision (the first dropped term, u^10/39916800, is below
// 3e-18) and cheaper than sin().
double sinc(double u) {
  constexpr double kSeriesBelow = 0.1;
  if (std::abs(u) < kSeriesBelow) {
    const double u2 = u * u;
    return 1.0 - u2 / 6.0 * (1.0 - u2 / 20.0 * (1.0 - u2 / 42.0 * (1.0 - u2 / 72.0)));
  }
  return std::sin(u) / u;
}

}  // namespace

Pose2 integrate_unicycle(const Pose2& start, const Twist& twist, double dt) {
  // A constant twist moves R along a circular arc. Its chord has length
  // v dt sin(turn/2)/(turn/2) and points along the mid-step heading. Written this way the
  // arc needs no division by w, and as turn -> 0 it becomes the straight line v dt.
  const double turn = twist.angular * dt;  // [rad]
  const double chord = twist.linear * dt * sinc(0.5 * turn);
  const double chord_heading = start.theta + 0.5 * turn;
  return {start.x + chord * std::cos(chord_heading), start.y + chord * std::sin(chord_heading),
          wrap_angle(start.theta + turn)};
}

}  // namespace wmr
