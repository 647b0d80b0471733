#include "trajectory/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wmr {

Polyline::Polyline(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {
  for (std::size_t first = 0; first + 1 < vertices_.size(); first += kBlockSegments) {
    const std::size_t last = std::min(first + kBlockSegments, vertices_.size() - 1);
    Vec2 low = vertices_[first];
    Vec2 high = low;
    for (std::size_t i = first; i <= last; ++i) {
      low = low.cwiseMin(vertices_[i]);
      high = high.cwiseMax(vertices_[i]);
    }
    const Vec2 centre = 0.5 * (low + high);
    double radius = 0.0;
    for (std::size_t i = first; i <= last; ++i) {
      radius = std::max(radius, (vertices_[i] - centre).norm());
    }
    blocks_.push_back({first, centre, radius});
  }
}

Polyline Polyline::sample(const Trajectory& trajectory, double duration, double step) {
  const auto intervals = static_cast<std::size_t>(std::ceil(duration / step));
  std::vector<Vec2> vertices;
  vertices.reserve(intervals + 1);
  for (std::size_t i = 0; i <= intervals; ++i) {
    const double t = std::min(duration, static_cast<double>(i) * step);
    vertices.push_back(trajectory.at(t).position);
  }
  return Polyline(std::move(vertices));
}

double Polyline::block_distance_sq(const Block& block, const Vec2& point) const {
  const std::size_t last = std::min(block.first + kBlockSegments, vertices_.size() - 1);
  double best_sq = std::numeric_limits<double>::infinity();
  for (std::size_t i = block.first; i < last; ++i) {
    const Vec2 a = vertices_[i];
    const Vec2 ab = vertices_[i + 1] - a;
    const Vec2 ap = point - a;
    const double length_sq = ab.squaredNorm();
    const double along = length_sq > 0.0 ? std::clamp(ap.dot(ab) / length_sq, 0.0, 1.0) : 0.0;
    best_sq = std::min(best_sq, (ap - along * ab).squaredNorm());
  }
  return best_sq;
}

double Polyline::distance(const Vec2& point) const {
  if (blocks_.empty()) return (point - vertices_.front()).norm();
  // Scan the block whose circle is nearest first, for a tight bound, then only the blocks
  // whose circles come closer than that bound.
  std::size_t nearest = 0;
  double nearest_bound = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < blocks_.size(); ++j) {
    const double bound = (point - blocks_[j].centre).norm() - blocks_[j].radius;
    if (bound < nearest_bound) {
      nearest_bound = bound;
      nearest = j;
    }
  }
  double best = std::sqrt(block_distance_sq(blocks_[nearest], point));
  for (std::size_t j = 0; j < blocks_.size(); ++j) {
    if (j == nearest) continue;
    if ((point - blocks_[j].centre).norm() - blocks_[j].radius < best) {
      best = std::min(best, std::sqrt(block_distance_sq(blocks_[j], point)));
    }
  }
  return best;
}
}  // namespace wmr
