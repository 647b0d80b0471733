#include "trajectory/analytic.hpp"

#include <cmath>
#include <numbers>

namespace wmr {

ReferenceSample LineTrajectory::at(double t) const {
  return {params_.start + params_.velocity * t, params_.velocity, Vec2::Zero()};
}

ReferenceSample CircleTrajectory::at(double t) const {
  const double w = params_.angular_speed;
  const double angle = w * t + params_.phase;
  const Vec2 radial{std::cos(angle), std::sin(angle)};
  const Vec2 tangent{-radial.y(), radial.x()};
  return {params_.center + params_.radius * radial, params_.radius * w * tangent,
          -params_.radius * w * w * radial};
}

std::optional<double> CircleTrajectory::period() const {
  if (params_.angular_speed == 0.0) return std::nullopt;
  return 2.0 * std::numbers::pi / std::abs(params_.angular_speed);
}

std::optional<double> SinusoidTrajectory::period() const {
  // Only without the y drift does the carrot come back over the same ground.
  if (params_.speed_y != 0.0 || params_.angular_frequency == 0.0) return std::nullopt;
  return 2.0 * std::numbers::pi / std::abs(params_.angular_frequency);
}

ReferenceSample SinusoidTrajectory::at(double t) const {
  const double w = params_.angular_frequency;
  const double a = params_.amplitude;
  return {params_.origin + Vec2{a * std::sin(w * t), params_.speed_y * t},
          Vec2{a * w * std::cos(w * t), params_.speed_y}, Vec2{-a * w * w * std::sin(w * t), 0.0}};
}

ReferenceSample SpiralTrajectory::at(double t) const {
  const double g = params_.growth;
  const double w = params_.angular_speed;
  const double radius = params_.scale * std::exp(g * t);
  const double c = std::cos(w * t);
  const double s = std::sin(w * t);
  // d/dt [R(t) (c, s)] = R (g c - w s, g s + w c), and once more
  // R ((g^2 - w^2) c - 2 g w s, (g^2 - w^2) s + 2 g w c).
  const double radial_gain = g * g - w * w;
  return {radius * Vec2{c, s}, radius * Vec2{g * c - w * s, g * s + w * c},
          radius * Vec2{radial_gain * c - 2 * g * w * s, radial_gain * s + 2 * g * w * c}};
}

}  // namespace wmr
