#include "trajectory/samples.hpp"

#include <algorithm>

namespace wmr {

SamplesTrajectory::SamplesTrajectory(const SamplesParams& params) : t_(params.t) {
  const std::size_t n = t_.size();
  position_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) position_.emplace_back(params.x[i], params.y[i]);

  auto secant = [&](std::size_t i) {  // slope over [t_i, t_{i+1}]
    return Vec2((position_[i + 1] - position_[i]) / (t_[i + 1] - t_[i]));
  };
  tangent_.resize(n);
  if (n == 2) {
    tangent_[0] = tangent_[1] = secant(0);
    return;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h_left = t_[i] - t_[i - 1];
    const double h_right = t_[i + 1] - t_[i];
    tangent_[i] = (h_right * secant(i - 1) + h_left * secant(i)) / (h_left + h_right);
  }
  // End tangents of the parabolas through the first three and the last three samples.
  const double h0 = t_[1] - t_[0];
  const double h1 = t_[2] - t_[1];
  tangent_[0] = secant(0) + (secant(0) - secant(1)) * h0 / (h0 + h1);
  const double hl = t_[n - 1] - t_[n - 2];
  const double hk = t_[n - 2] - t_[n - 3];
  tangent_[n - 1] = secant(n - 2) + (secant(n - 2) - secant(n - 3)) * hl / (hl + hk);
}

ReferenceSample SamplesTrajectory::at(double t) const {
  if (t < t_.front()) return {position_.front(), Vec2::Zero()};
  if (t > t_.back()) return {position_.back(), Vec2::Zero()};
  // The last sample's time belongs to the last interval, at s = 1.
  const std::size_t i =
      std::min(static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1,
               t_.size() - 2);
  const double h = t_[i + 1] - t_[i];
  const double s = (t - t_[i]) / h;  // in [0, 1]
  // Cubic Hermite basis functions and their derivatives with respect to s.
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s);
  const double h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s);
  const double h11 = s * s * (s - 1);
  const double d00 = 6 * s * (s - 1);
  const double d10 = (1 - s) * (1 - 3 * s);
  const double d01 = -d00;
  const double d11 = s * (3 * s - 2);
  // Their second derivatives.
  const double a00 = 12 * s - 6;
  const double a10 = 6 * s - 4;
  const double a11 = 6 * s - 2;
  const Vec2& p0 = position_[i];
  const Vec2& p1 = position_[i + 1];
  const Vec2& m0 = tangent_[i];
  const Vec2& m1 = tangent_[i + 1];
  return {h00 * p0 + h10 * h * m0 + h01 * p1 + h11 * h * m1,
          (d00 * p0 + d10 * h * m0 + d01 * p1 + d11 * h * m1) / h,
          (a00 * p0 + a10 * h * m0 - a00 * p1 + a11 * h * m1) / (h * h)};
}

}  // namespace wmr
