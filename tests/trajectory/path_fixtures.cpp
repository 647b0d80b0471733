#include "trajectory/path_fixtures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace wmr::test {

double brute_force_distance(const Polyline& path, const Vec2& point) {
  const std::vector<Vec2>& v = path.vertices();
  double best = (point - v.front()).norm();
  for (std::size_t k = 0; k + 1 < v.size(); ++k) {
    const Vec2 ab = v[k + 1] - v[k];
    const double along = std::clamp((point - v[k]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (point - v[k] - along * ab).norm());
  }
  return best;
}

Polyline laps_of_a_circle(std::size_t segments, double laps) {
  const double step = 2.0 * std::numbers::pi * laps / (static_cast<double>(segments) + 0.5);
  std::vector<Vec2> vertices;
  vertices.reserve(segments + 1);
  for (std::size_t k = 0; k <= segments; ++k) {
    const double angle = step * static_cast<double>(k);
    vertices.push_back({2.0 * std::cos(angle), 2.0 * std::sin(angle)});
  }
  return Polyline(std::move(vertices));
}

}  // namespace wmr::test
