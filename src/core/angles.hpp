#pragma once

#include <cmath>
#include <numbers>

namespace wmr {

/// Wraps an angle [rad] into (-pi, pi].
inline double wrap_angle(double angle) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTwoPi = 2.0 * kPi;
  // Most angles in the loop are at most one turn out; remainder() is the slow general case.
  if (angle > -kPi && angle <= kPi) return angle;
  if (angle > kPi && angle <= 3.0 * kPi) return angle - kTwoPi;
  if (angle > -3.0 * kPi && angle <= -kPi) return angle + kTwoPi;
  double wrapped = std::remainder(angle, kTwoPi);  // in [-pi, pi]
  // remainder() maps odd multiples of pi to -pi half the time; the contract is (-pi, pi].
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  return wrapped;
}

}  // namespace wmr
